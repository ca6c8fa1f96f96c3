// The window's frame pacing (ui/studio/frame_pacer.hpp): idle and active rates, and input that
// ends an idle wait without drawing faster than the active rate.
#include "ui/studio/frame_pacer.hpp"

#include <gtest/gtest.h>

using es::studio::FramePacer;
using std::chrono::milliseconds;

namespace {
const FramePacer::clock::time_point t0{};  // the clock's epoch: only differences matter
double ms_after(FramePacer::clock::time_point t, FramePacer::clock::time_point from) {
  return std::chrono::duration<double, std::milli>(t - from).count();
}
}  // namespace

TEST(FramePacer, ActiveForASecondAfterInputThenIdle) {
  FramePacer p(60, 10, t0);
  EXPECT_FALSE(p.idle(t0 + milliseconds(999)));
  EXPECT_TRUE(p.idle(t0 + milliseconds(1000)));
  const auto frame = t0 + milliseconds(1500);
  EXPECT_NEAR(ms_after(p.next_frame(frame, frame), frame), 100.0, 1e-3);  // idle: 10 a second
  p.input(t0 + milliseconds(1490));
  EXPECT_FALSE(p.idle(frame));
  EXPECT_NEAR(ms_after(p.next_frame(frame, frame), frame), 1000.0 / 60, 1e-3);
  EXPECT_TRUE(p.idle(t0 + milliseconds(2490)));
}

TEST(FramePacer, InputEndsAnIdleWaitButNeverBeatsTheActiveRate) {
  FramePacer p(60, 10, t0);
  const auto frame = t0 + milliseconds(5000);  // idle for seconds
  ASSERT_NEAR(ms_after(p.next_frame(frame, frame), frame), 100.0, 1e-3);
  // A mouse event 4 ms into the wait: the next frame comes 1/60 s after this one began, not at once.
  const auto event = frame + milliseconds(4);
  p.input(event);
  EXPECT_NEAR(ms_after(p.next_frame(frame, event), frame), 1000.0 / 60, 1e-3);
  // An event 40 ms into the wait: the active period is over, so the frame is due at once.
  const auto late = frame + milliseconds(40);
  p.input(late);
  EXPECT_LT(p.next_frame(frame, late), late);
  // Events every millisecond still give one frame per 1/60 s.
  int frames = 0;
  auto start = frame;
  for (auto t = frame; t < frame + milliseconds(1000); t += milliseconds(1)) {
    p.input(t);
    if (t >= p.next_frame(start, t)) {
      ++frames;
      start = t;
    }
  }
  EXPECT_GE(frames, 55);
  EXPECT_LE(frames, 60);
}

TEST(FramePacer, AnOlderInputDoesNotMoveTheLastOneBack) {
  FramePacer p(60, 10, t0);
  p.input(t0 + milliseconds(3000));
  p.input(t0 + milliseconds(2000));
  EXPECT_FALSE(p.idle(t0 + milliseconds(3500)));
}
