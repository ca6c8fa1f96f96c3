// Goldens of every view from fixed synthetic states (tests/golden/*.png).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/rng.hpp"
#include "engine/tasks/puck/puck_task.hpp"
#include "tests/ui/golden.hpp"
#include "tests/ui/synthetic.hpp"
#include "tests/ui/test_renderer.hpp"
#include "ui/views/curves_view.hpp"
#include "ui/views/outcome_view.hpp"
#include "ui/views/puck_view.hpp"
#include "ui/views/reacher_view.hpp"
#include "ui/views/table_tennis_view.hpp"
#include "ui/views/table_top_view.hpp"

namespace es::ui {
namespace {

constexpr int kW = 1280, kH = 720;
const Rect kFrame{0, 0, kW, kH};

void expect_golden(const std::string& name, const DrawList& dl, int w = kW, int h = kH) {
  const Image img = testing::renderer().render(dl, w, h);
  const std::string msg = testing::check_golden(name, img);
  EXPECT_TRUE(msg.empty()) << msg;
}

TEST(ViewGolden, ReacherFinalArms) {
  const ReacherSceneData d = testing::synthetic_reacher();
  DrawList dl;
  ReacherView::draw(dl, d, ReacherView::default_camera(d, kFrame), kFrame);
  expect_golden("reacher_final_arms", dl);
}

TEST(ViewGolden, ReacherAnimatedRollout) {
  ReacherSceneData d = testing::synthetic_reacher(12);
  d.animated = 4;
  d.step = 45;
  d.title = "Reacher: rollout 4 at t = 0.45 s over the final configurations (synthetic)";
  DrawList dl;
  ReacherView::draw(dl, d, ReacherView::default_camera(d, kFrame), kFrame);
  expect_golden("reacher_animated", dl);
}

TEST(ViewGolden, OutcomeHeatmap) {
  const OutcomeViewData d = testing::synthetic_outcomes_2d(testing::synthetic_reacher());
  DrawList dl;
  OutcomeView::draw(dl, d, OutcomeView::default_camera(d, kFrame), kFrame);
  expect_golden("outcomes_heatmap", dl);
}

// Samples that collapsed to a dot (REPS at the end of a reacher run: an outcome area of 1e-8
// m^2): an inset zoomed to their extent, with its scale bar.
TEST(ViewGolden, OutcomeCollapsedInset) {
  OutcomeViewData d = testing::synthetic_outcomes_2d(testing::synthetic_reacher());
  d.update.reset();
  d.points.resize(30, 2);
  for (Eigen::Index i = 0; i < d.points.rows(); ++i) {
    const double t = static_cast<double>(i);
    d.points(i, 0) = 2.9 + 6e-5 * std::sin(1.7 * t) * std::cos(0.3 * t);
    d.points(i, 1) = 0.1 + 3e-5 * std::cos(2.3 * t);
  }
  d.title = "REPS: outcomes collapsed to a dot (synthetic)";
  DrawList dl;
  OutcomeView::draw(dl, d, OutcomeView::default_camera(d, kFrame), kFrame);
  expect_golden("outcomes_collapsed", dl);
}

TEST(ViewGolden, OutcomeHistogram1D) {
  const OutcomeViewData d = testing::synthetic_outcomes_1d();
  DrawList dl;
  OutcomeView::draw(dl, d, OutcomeView::default_camera(d, kFrame), kFrame);
  expect_golden("outcomes_histogram", dl);
}

TEST(ViewGolden, OutcomeClasses) {
  const OutcomeViewData d = testing::synthetic_outcomes_finite();
  DrawList dl;
  OutcomeView::draw(dl, d, OutcomeView::default_camera(d, kFrame), kFrame);
  expect_golden("outcomes_classes", dl);
}

TEST(ViewGolden, LearningCurves) {
  DrawList dl;
  CurvesView::draw(dl, testing::synthetic_curves(), Rect{0, 0, 1800, 560});
  expect_golden("curves", dl, 1800, 560);
}

// A reacher-like start: the reward from -2e5 to about -400 (a symlog axis, so that the ends of
// the runs read apart), and a policy entropy that falls within 15 iterations and then moves by a
// nat (the axis fitted to the later iterations, the start clipped and marked).
TEST(ViewGolden, LearningCurvesSymlogAndClippedStart) {
  CurvesData d;
  d.title = "Learning curves with a steep start (synthetic)";
  CurvesData::Metric reward{"reward_mean", "average reward [task units]", {}};
  CurvesData::Metric entropy{"policy_entropy", "policy entropy [nats]", {}};
  for (int r = 0; r < 3; ++r) {
    CurveSeries sr, se;
    sr.label = se.label = r == 0 ? "reps" : r == 1 ? "more" : "empowered, \u03b2 = 1000";
    sr.trials = se.trials = 5;
    for (int it = 0; it < 75; ++it) {
      const double rate = r == 1 ? 0.12 : 0.6;
      sr.iteration.push_back(it);
      sr.mean.push_back(-2e5 * std::exp(-rate * it) - 300 - 90 * r);
      sr.std.push_back(0.2 * (2e5 * std::exp(-rate * it)) + 20);
      se.iteration.push_back(it);
      se.mean.push_back(40 - 290 * (1 - std::exp(-0.3 * it)) - 0.02 * it + 1.5 * r);
      se.std.push_back(0.3);
    }
    reward.runs.push_back(sr);
    entropy.runs.push_back(se);
  }
  d.metrics = {reward, entropy};
  DrawList dl;
  CurvesView::draw(dl, d, Rect{0, 0, 1400, 560});
  expect_golden("curves_steep_start", dl, 1400, 560);
}

TEST(ViewGolden, TableTennisScene) {
  const TableTennisSceneData d = testing::synthetic_table_tennis();
  DrawList dl;
  TableTennisView::draw(dl, d, TableTennisView::default_camera(kFrame), kFrame);
  expect_golden("table_tennis_ball_paths", dl);
}

TEST(ViewGolden, TableTopLandingPoints) {
  TableTennisSceneData d = testing::synthetic_table_tennis();
  d.title = "Empowered Skills: landing points (synthetic)";
  DrawList dl;
  TableTopView::draw(dl, d, TableTopView::default_camera(d, kFrame), kFrame);
  expect_golden("table_top_landing_points", dl);
}

// The puck table from simulated rollouts of the initial policy (Box2D is deterministic): paths,
// resting places, the goal's thirds, and one rollout's arm, paddle and puck mid-slide.
TEST(ViewGolden, PuckTable) {
  const PuckTask task(PuckOptions::from_json(nlohmann::json::object()));
  Rng rng(3);
  const Mat theta = task.initial_policy().sample(rng, 20);
  PuckSceneData d;
  for (Eigen::Index i = 0; i < theta.rows(); ++i) {
    const Rollout r = task.rollout(theta.row(i).transpose(), 1, true);
    d.samples.push_back(std::any_cast<const PuckTrace&>(r.trace));
  }
  d.animated = 2;
  d.step = 130;
  d.title = "Puck: 20 rollouts of the initial policy, rollout 2 at t = 1.3 s";
  DrawList dl;
  PuckView::draw(dl, d, PuckView::default_camera(d, kFrame), kFrame);
  expect_golden("puck_table", dl);
}

}  // namespace
}  // namespace es::ui
