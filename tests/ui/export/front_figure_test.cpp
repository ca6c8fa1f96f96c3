// fig_front.png (ui/export/front_figure.hpp): the paper's rows it finds, the beta labels, and a
// golden of the figure from a fixed synthetic front (tests/golden/fig_front.png).
#include "ui/export/front_figure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "engine/core/error.hpp"
#include "tests/ui/golden.hpp"
#include "tests/ui/test_renderer.hpp"

namespace es::ui {
namespace {

TEST(FrontFigure, FindsThePapersTableForTheTaskAndOutcome) {
  std::string table;
  const auto reacher = paper_rows("reacher", "middle-joint", &table);
  ASSERT_EQ(reacher.size(), 5u);
  EXPECT_EQ(table, "Table I");
  EXPECT_EQ(reacher[0].algorithm, "reps");
  EXPECT_FALSE(reacher[0].beta.has_value());
  EXPECT_DOUBLE_EQ(reacher[0].reward.mean, -3900);
  EXPECT_DOUBLE_EQ(reacher[0].outcome_entropy.mean, -17.394);
  EXPECT_EQ(reacher[4].algorithm, "empowered");
  EXPECT_DOUBLE_EQ(*reacher[4].beta, 10000);
  const auto tt = paper_rows("table-tennis", "landing-position", &table);
  ASSERT_EQ(tt.size(), 4u);
  EXPECT_EQ(table, "Table II");
  EXPECT_DOUBLE_EQ(tt[0].reward.mean, 18.124);
  // Another outcome is not the paper's experiment.
  EXPECT_TRUE(paper_rows("reacher", "end-effector").empty());
  EXPECT_TRUE(paper_rows("table-tennis", "landing-speed").empty());
}

TEST(FrontFigure, BetaLabels) {
  EXPECT_EQ(beta_text(10), "10");
  EXPECT_EQ(beta_text(31.622776601683793), "31.6");
  EXPECT_EQ(beta_text(316.22776601683796), "316");
  EXPECT_EQ(beta_text(3162.2776601683795), "3162");
  EXPECT_EQ(beta_text(10000), "1e4");
  EXPECT_EQ(beta_text(31622.776601683792), "3.2e4");
  EXPECT_EQ(beta_text(0.5), "0.5");
}

TEST(FrontFigure, NotASweepIsRefused) {
  const auto dir = std::filesystem::temp_directory_path() / "es_front_figure_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  EXPECT_THROW(load_front(dir), InputError);              // no plan.json
  EXPECT_THROW(load_front(dir / "missing"), InputError);  // not a directory
  std::filesystem::remove_all(dir);
}

// A reacher sweep like sweep_reacher_beta.json: entropy rising with beta, the reward flat and then
// falling, REPS at the low-entropy end and MORE beside the curve.
FrontData synthetic_front() {
  FrontData d;
  d.title = "Reacher: reward against outcome entropy over beta (synthetic)";
  d.task = "reacher";
  d.outcome = "middle-joint";
  d.area_unit = "m\u00b2";
  d.points = 33;
  d.done = 33;
  const auto add = [&](const std::string& algorithm, std::optional<double> beta, double reward, double reward_std,
                       double entropy, double entropy_std, double area, bool front) {
    FrontSetting s;
    s.algorithm = algorithm;
    s.beta = beta;
    s.reward = {reward, reward_std};
    s.outcome_entropy = {entropy, entropy_std};
    s.outcome_area = {area, 0.4 * area};
    s.non_dominated = front;
    s.seeds = s.seeds_done = 3;
    d.settings.push_back(s);
  };
  add("reps", std::nullopt, -480, 45, -17.8, 1.4, 2.7e-8, true);
  add("more", std::nullopt, -150, 100, -7.0, 2.0, 4.2e-3, true);
  for (int k = 0; k < 9; ++k) {
    const double beta = 10 * std::pow(10.0, 0.5 * k);
    const double reward = -700 - (k > 5 ? 900.0 * (k - 5) * (k - 5) : 0.0);
    add("empowered", beta, reward, 300, -12.5 + 1.05 * k, 0.6, 5e-6 * std::pow(3.0, k), k >= 7);
  }
  d.paper = paper_rows(d.task, d.outcome, &d.paper_table);
  return d;
}

TEST(ViewGolden, FrontFigure) {
  const FigureFile f = front_figure(synthetic_front());
  EXPECT_EQ(f.name, "fig_front");
  const Image img = testing::renderer().render(f.draw_list, f.width, f.height);
  EXPECT_EQ(img.width, 1800);
  EXPECT_EQ(img.height, 760);
  const std::string msg = testing::check_golden("fig_front", img);
  EXPECT_TRUE(msg.empty()) << msg;
}

}  // namespace
}  // namespace es::ui
