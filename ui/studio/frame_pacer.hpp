#pragma once
// When the window's frame loop draws its next frame. Xvfb and some drivers do not pace swaps,
// and under llvmpipe a 1280x720 frame costs about 15 ms of CPU, so the loop paces itself: for a
// second after any input at `max_fps`, otherwise at `idle_fps`. Input ends an idle wait early,
// but never starts a frame sooner than 1/max_fps after the last one began: a mouse or a
// dragged slider sends events faster than 60 a second, and drawing one frame per event (75-80
// frames a second, measured with the mouse moved at 60 Hz) took the cores the learner needs.
#include <chrono>

namespace es::studio {

class FramePacer {
 public:
  using clock = std::chrono::steady_clock;
  FramePacer(int max_fps, int idle_fps, clock::time_point start);
  // Input arrived at `t`: the active pace for the next second.
  void input(clock::time_point t);
  // Whether nobody has touched the window for a second at `now`.
  bool idle(clock::time_point now) const;
  // When the frame after one that began at `frame_start` is due, judged at `now`.
  clock::time_point next_frame(clock::time_point frame_start, clock::time_point now) const;

 private:
  clock::duration active_period_, idle_period_;
  clock::time_point last_input_;
};

}  // namespace es::studio
