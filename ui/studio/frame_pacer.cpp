#include "ui/studio/frame_pacer.hpp"

#include <algorithm>

namespace es::studio {

namespace {
FramePacer::clock::duration period(int fps) {
  return std::chrono::duration_cast<FramePacer::clock::duration>(std::chrono::duration<double>(1.0 / std::max(fps, 1)));
}
}  // namespace

FramePacer::FramePacer(int max_fps, int idle_fps, clock::time_point start)
    : active_period_(period(max_fps)), idle_period_(period(idle_fps)), last_input_(start) {}

void FramePacer::input(clock::time_point t) {
  last_input_ = std::max(last_input_, t);
}

bool FramePacer::idle(clock::time_point now) const {
  return now - last_input_ >= std::chrono::seconds(1);
}

FramePacer::clock::time_point FramePacer::next_frame(clock::time_point frame_start, clock::time_point now) const {
  return frame_start + (idle(now) ? idle_period_ : active_period_);
}

}  // namespace es::studio
