// The views that change once per iteration keep up with the learner while the scene's replay
// redraws the scene in every frame (app_state.hpp, data_redraw_done): at the idle pace the scene
// is redrawn in every frame, and when it took the one data redraw a frame allows, the curves were
// never redrawn again.
#include <gtest/gtest.h>

#include "tests/studio/headless_app.hpp"

using namespace es::studio;
using es::studio::testing::HeadlessApp;
using es::studio::testing::test_options;

namespace {

TEST(DataRedraws, TheCurvesFollowTheLearnerWhileTheSceneRedrawsInEveryFrame) {
  AppOptions o = test_options("reacher");
  o.start_paused = false;
  o.settings.replay = true;
  HeadlessApp h(std::move(o));
  AppState& st = h.state();
  // The idle pace's intervals at the headless test's frame rate: the scene's replay and the
  // snapshots in every frame, the per-iteration views as often as they are allowed.
  st.live_redraw_interval = 0.0;
  st.idle_redraw_interval = 0.0;
  h.app().set_idle(true);
  h.frame();
  ASSERT_TRUE(es::studio::testing::frames_until(h, [&] { return st.frame_snapshot->iteration >= 3; }));
  h.frame(2);
  const es::ui::Image before = st.curves.read_pixels();
  const int at = st.frame_snapshot->iteration;
  ASSERT_TRUE(es::studio::testing::frames_until(h, [&] { return st.frame_snapshot->iteration >= at + 10; }));
  // Then frames until the curves show it (a redraw waits three times the last one's cost, which
  // a loaded machine makes longer than the reacher's ten iterations: two frames were not always
  // enough); with the bug they never do.
  const bool redrawn = es::studio::testing::frames_until(
      h, [&] { return st.curves.read_pixels().rgba != before.rgba; }, 1000);
  EXPECT_TRUE(redrawn) << "the curves still show iteration " << at << " or earlier";
}

}  // namespace
