// Goldens of every view from fixed synthetic states (tests/golden/*.png).
#include <gtest/gtest.h>

#include "tests/ui/golden.hpp"
#include "tests/ui/synthetic.hpp"
#include "tests/ui/test_renderer.hpp"
#include "ui/views/curves_view.hpp"
#include "ui/views/outcome_view.hpp"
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

}  // namespace
}  // namespace es::ui
