#include "ui/studio/picture_turns.hpp"

namespace es::studio {

bool PictureTurns::take_turn(const void* canvas, int frame) {
  bool in_line = false;
  for (Waiting& w : waiting_) {
    if (w.canvas == canvas) w.asked_frame = frame, in_line = true;
  }
  // Whoever waits first but was not drawn in the last frame or this one has lost its turn.
  while (!waiting_.empty() && waiting_.front().canvas != canvas && waiting_.front().asked_frame < frame - 1) {
    waiting_.pop_front();
  }
  const bool first = waiting_.empty() || waiting_.front().canvas == canvas;
  if (shown_frame_ == frame || !first) {
    if (!in_line) waiting_.push_back({canvas, frame});
    return false;
  }
  if (!waiting_.empty()) waiting_.pop_front();
  shown_frame_ = frame;
  return true;
}

void PictureTurns::forget(const void* canvas) {
  std::erase_if(waiting_, [&](const Waiting& w) { return w.canvas == canvas; });
}

}  // namespace es::studio
