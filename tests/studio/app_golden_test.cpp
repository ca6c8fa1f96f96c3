// Whole-window goldens of the app at fixed states: learners paused after a given number of
// iterations, a fixed number of frames at a fixed time step, the default layout (no imgui.ini)
// and no frame-time readout. Compared with tests/ui/golden.hpp's tolerance scheme.
#include <gtest/gtest.h>

#include "tests/studio/headless_app.hpp"
#include "tests/ui/golden.hpp"

namespace es::studio::testing {
namespace {

void step_all(HeadlessApp& h, int iterations) {
  for (int i = 0; i < iterations; ++i) h.state().learners.step();
  for (int k = 0; k < h.state().learners.size(); ++k) {
    ASSERT_TRUE(h.state().learners.at(k).wait_for_iteration(iterations, std::chrono::seconds(120)));
  }
}

TEST(AppGolden, ReacherEmpoweredAfterThreeIterations) {
  AppOptions o = test_options("reacher", 30);
  o.config.algorithm = "empowered";
  o.config.update.beta = 1000;
  HeadlessApp h(std::move(o));
  step_all(h, 3);
  expect_app_golden(h, "app_reacher");
}

TEST(AppGolden, TableTennisAfterTwoIterations) {
  AppOptions o = test_options("table-tennis", 20);
  o.config.algorithm = "reps";
  HeadlessApp h(std::move(o));
  step_all(h, 2);
  expect_app_golden(h, "app_table_tennis");
}

// The third task in the window, from its live scene's registration alone
// (ui/studio/scenes/puck_live_scene.cpp): the table, the puck paths, the outcome view.
TEST(AppGolden, PuckEmpoweredAfterThreeIterations) {
  AppOptions o = test_options("puck", 30);
  o.config.algorithm = "empowered";
  o.config.update.beta = 1000;
  HeadlessApp h(std::move(o));
  step_all(h, 3);
  expect_app_golden(h, "app_puck");
}

TEST(AppGolden, CompareRepsWithEmpowered) {
  AppOptions o = test_options("reacher", 30);
  o.config.algorithm = "reps";
  HeadlessApp h(std::move(o));
  ASSERT_TRUE(h.state().learners.add("empowered", 1000));
  h.state().learners.set_active(1);
  step_all(h, 4);
  expect_app_golden(h, "app_compare");
}

TEST(AppGolden, RankViewAndLearnedUtility) {
  AppOptions o = test_options("reacher", 30);
  o.config.algorithm = "empowered";
  o.config.update.beta = 1000;
  HeadlessApp h(std::move(o));
  step_all(h, 2);
  h.frame(2);
  h.click(h.at("rank_tab"));
  h.click(h.at("rank_pick"));
  h.click(h.at("rank_confirm"));
  auto events = [](const Snapshot& s) { return s.feedback ? s.feedback->events().size() : std::size_t{0}; };
  for (int i = 0; i < 2000 && events(*h.state().learners.active_snapshot()) != 1; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(events(*h.state().learners.active_snapshot()), 1u);
  h.click(h.at("rank_pick"));
  h.click(h.at("heatmap_utility"));
  h.state().rank.mark_best(1);
  h.state().rank.mark_worst(4);
  expect_app_golden(h, "app_rank_utility");
}

}  // namespace
}  // namespace es::studio::testing
