// The window's frame kept between frames (ui/studio/retained_frame.hpp): with a learner running,
// the mouse moving over widgets and a click that changes the layout, every frame drawn only
// where it changed equals the same frame drawn whole, pixel for pixel.
#include <gtest/gtest.h>
#include <imgui.h>

#include <chrono>
#include <thread>

#include "tests/studio/headless_app.hpp"

using namespace es::studio;
using es::studio::testing::HeadlessApp;
using es::studio::testing::test_options;

TEST(RetainedFrame, EveryFrameDrawnWhereItChangedEqualsItDrawnWhole) {
  AppOptions o = test_options("reacher", 20);
  o.start_paused = false;  // numbers, curves and pictures change while the test runs
  o.settings.show_frame_stats = true;
  o.settings.replay = true;
  HeadlessApp h(std::move(o));
  h.frame(3);
  const ImVec2 over[] = {h.at("beta"), h.at("pause"), h.at("step"), h.at("outcome"), h.at("scene")};
  int partial = 0, none = 0;
  for (int i = 0; i < 80; ++i) {
    ImGuiIO& io = ImGui::GetIO();
    const ImVec2 p = over[(i / 8) % 5];
    io.MousePos = ImVec2(p.x + static_cast<float>(i % 8), p.y);
    // Clicks: pause (its label and the learner's state change), then step while paused.
    io.MouseDown[0] = i == 50 || i == 51 || i == 58 || i == 59;
    if (i >= 64 && i < 76) {  // the beta slider's grab dragged: it leaves pixels where it was
      io.MousePos = ImVec2(over[0].x - 30 + 5 * static_cast<float>(i - 64), over[0].y);
      io.MouseDown[0] = i < 75;
    }
    h.frame();
    const double share = h.last_share();
    partial += share > 0 && share < 0.5;
    none += share == 0;
    const es::ui::Image kept = h.pixels(), whole = h.whole_redraw();
    ASSERT_EQ(kept.rgba.size(), whole.rgba.size());
    std::size_t differ = 0;
    for (std::size_t b = 0; b < kept.rgba.size(); ++b) differ += kept.rgba[b] != whole.rgba[b];
    ASSERT_EQ(differ, 0u) << "bytes differ in frame " << i << " (" << 100 * share << " % redrawn)";
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
  }
  // Not a test of whole frames only: many frames redrew a part of the window or nothing.
  EXPECT_GT(partial + none, 20);  // whole ones: each picture redrawn in place here (no picture thread)
  EXPECT_GT(partial, 5);
}

// The panels take new snapshots at most every live_redraw_interval (App::frame), so numbers do
// not change in every frame; a snapshot answering a command is shown in the next frame.
TEST(ShownSnapshots, TheyWaitForTheIntervalButNotForTheAnswerToACommand) {
  AppOptions o = test_options("reacher", 20);
  o.start_paused = false;
  HeadlessApp h(std::move(o));
  h.frame(2);
  AppState& st = h.state();
  st.live_redraw_interval = 1e9;  // from now on only a command's answer refreshes them
  const auto shown = st.frame_snapshot;
  const int at = st.learners.active_snapshot()->iteration;
  ASSERT_TRUE(es::studio::testing::frames_until(h, [&] { return st.learners.active_snapshot()->iteration > at + 5; }));
  EXPECT_EQ(st.frame_snapshot, shown);  // the learner went on; the panels kept theirs
  st.learners.active().set_beta(123.0);
  // Waits without frames: the next frame must be the one that shows it.
  for (int i = 0; i < 3000 && st.learners.active().snapshot()->config.update.beta != 123.0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(st.learners.active().snapshot()->config.update.beta, 123.0);
  h.frame();
  EXPECT_EQ(st.frame_snapshot->config.update.beta, 123.0);
}
