// The Plots panel's Trade-off tab (issue 13): a sweep directory opened and its front drawn, a
// point's numbers on hover and its samples in the Outcomes view on a click; a sweep started in the
// background from the live learner's settings, run to the end, and one cancelled and resumed.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/core/atomic_file.hpp"
#include "engine/sweep/sweep_directory.hpp"
#include "engine/sweep/sweep_runner.hpp"
#include "tests/studio/headless_app.hpp"
#include "tests/ui/golden.hpp"
#include "ui/studio/tradeoff_panel.hpp"

namespace es::studio::testing {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(ES_TEST_OUTPUT_DIR) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Three points (REPS, Empowered at beta 100 and 1000; one seed), 2 iterations of 12 samples.
fs::path tiny_sweep(const std::string& task = "reacher") {
  const fs::path root = fresh_dir("tradeoff_sweep_" + task);
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(R"({
    "title": "tiny",
    "base": {"task": "reacher", "iterations": 2, "samples": 12, "trials": 1, "epsilon": 0.5, "seed": 7},
    "axes": {"algorithm": ["reps", "empowered"], "beta": [100, 1000], "seeds": 1}
  })");
  j["base"]["task"] = task;
  const SweepPreset preset = SweepPreset::parse(j, "tiny.json");
  const SweepPlan plan = make_plan(preset);
  const SweepDirectory dir(root);
  write_file_atomically(dir.plan_file(), plan.to_text());
  RunOptions o;
  o.keep_last = 1;
  const RunSummary s = run_shard(dir, plan, o);
  EXPECT_EQ(s.ran, 3u);
  return root;
}

// One learner iteration, then the sweep opened through the Trade-off tab's field and button;
// true once its front has a marker per setting (3).
bool open_sweep(HeadlessApp& h, const fs::path& sweep) {
  h.state().learners.step();
  if (!h.state().learners.active().wait_for_iteration(1, std::chrono::seconds(60))) return false;
  h.state().show_tradeoff_tab = true;
  h.frame(2);
  h.state().sweep_open_path = sweep.string();
  h.click(h.at("tradeoff_open"));
  TradeoffState& t = h.state().tradeoff;
  return frames_until(h, [&] { return t.front() && t.markers.size() == 3; });
}

ImVec2 marker_at(HeadlessApp& h, int i) {
  const WidgetRect r = h.state().widgets.at("tradeoff_front");
  const Eigen::Vector2f m = h.state().tradeoff.markers.at(static_cast<std::size_t>(i));
  return {r.min.x + m.x(), r.min.y + m.y()};
}

TEST(AppTradeoff, OpensASweepHoversAPointAndLoadsItsSamples) {
  const fs::path sweep = tiny_sweep();
  HeadlessApp h(test_options("reacher", 20));
  TradeoffState& t = h.state().tradeoff;
  ASSERT_TRUE(open_sweep(h, sweep));
  EXPECT_EQ(t.points(), 3);
  EXPECT_EQ(t.done(), 3);
  ASSERT_EQ(t.front()->settings.size(), 3u);
  EXPECT_EQ(t.front()->settings[0].algorithm, "reps");
  EXPECT_EQ(t.front()->settings[2].beta, 1000.0);

  // Away from every marker: no tooltip; on the Empowered point of beta 1000: its numbers.
  const WidgetRect r = h.state().widgets.at("tradeoff_front");
  h.move({r.min.x + 2, r.max.y - 2});
  h.frame();
  EXPECT_EQ(t.hovered, -1);
  EXPECT_TRUE(h.state().tradeoff_tooltip.empty());
  h.move(marker_at(h, 2));
  h.frame();
  EXPECT_EQ(t.hovered, 2);
  const std::string& tip = h.state().tradeoff_tooltip;
  EXPECT_NE(tip.find("empowered, \u03b2 = 1000"), std::string::npos) << tip;
  char reward[64];
  std::snprintf(reward, sizeof reward, "reward %.4g", t.front()->settings[2].reward.mean);
  EXPECT_NE(tip.find(reward), std::string::npos) << tip;
  EXPECT_NE(tip.find("outcome entropy"), std::string::npos) << tip;
  EXPECT_NE(tip.find("seeds done 1 of 1"), std::string::npos) << tip;

  // A click loads that point's final samples; the Outcomes view shows them with a legend line.
  h.click(marker_at(h, 2));
  ASSERT_TRUE(frames_until(h, [&] { return t.loaded().has_value(); }));
  EXPECT_EQ(t.loaded()->setting, 2);
  EXPECT_EQ(t.loaded()->outcomes.rows(), 12);
  EXPECT_EQ(t.loaded()->outcomes.cols(), 2);
  EXPECT_EQ(t.loaded()->outcome_space, "middle-joint");
  EXPECT_TRUE(t.loaded()->outcomes.allFinite());
  h.frame(2);
  h.at("sweep_point_legend");

  h.move({r.min.x + 2, r.max.y - 2});         // no tooltip in the golden
  h.state().sweep_open_path = "sweeps/tiny";  // nor the build directory's path
  expect_app_golden(h, "app_tradeoff");

  h.click(h.at("tradeoff_clear"));
  EXPECT_FALSE(t.loaded().has_value());
}

// Table tennis: a loaded point's landing points are drawn on the table (3-D and top view).
TEST(AppTradeoff, ATableTennisPointLoadsItsLandingPoints) {
  const fs::path sweep = tiny_sweep("table-tennis");
  HeadlessApp h(test_options("table-tennis", 12));
  TradeoffState& t = h.state().tradeoff;
  ASSERT_TRUE(open_sweep(h, sweep));
  h.click(marker_at(h, 2));
  ASSERT_TRUE(frames_until(h, [&] { return t.loaded().has_value(); }));
  EXPECT_EQ(t.loaded()->outcome_space, "landing-position");
  EXPECT_EQ(t.loaded()->outcomes.cols(), 2);
  // The scene draws them: pixels of the sweep's purple inside the scene, in both cameras, and none
  // once cleared.
  const auto purple_in_scene = [&] {
    h.frame(4);
    h.settle();
    const ui::Image img = h.screenshot();
    const WidgetRect r = h.state().widgets.at("scene");
    const ui::Color c = tradeoff_color();
    int n = 0;
    for (int y = static_cast<int>(r.min.y); y < static_cast<int>(r.max.y); ++y) {
      for (int x = static_cast<int>(r.min.x); x < static_cast<int>(r.max.x); ++x) {
        const std::uint8_t* p = img.pixel(x, y);
        n += std::abs(p[0] - c.r) < 12 && std::abs(p[1] - c.g) < 12 && std::abs(p[2] - c.b) < 12;
      }
    }
    return n;
  };
  EXPECT_GT(purple_in_scene(), 20);
  h.state().settings.tt_camera = TableTennisCamera::kTop;
  EXPECT_GT(purple_in_scene(), 20);
  t.clear_loaded();
  EXPECT_LT(purple_in_scene(), 5);
}

TEST(AppTradeoff, ABackgroundSweepRunsToTheEndAndACancelledOneResumes) {
  AppOptions o = test_options("reacher", 12);
  o.settings.output_dir = fresh_dir("tradeoff_app").string();
  HeadlessApp h(std::move(o));
  h.state().show_tradeoff_tab = true;
  h.frame(2);
  TradeoffState& t = h.state().tradeoff;
  t.refresh_seconds = 0.05;
  h.state().sweep_request = {
      .beta_from = 10, .beta_to = 1000, .beta_count = 2, .log_scale = true, .seeds = 1, .iterations = 2};
  h.click(h.at("tradeoff_start"));
  ASSERT_TRUE(t.running() || t.done() == 3);
  ASSERT_TRUE(t.dir().has_value());
  const fs::path dir = *t.dir();
  EXPECT_EQ(dir.parent_path(), fs::path(h.state().settings.output_dir) / "sweeps");
  ASSERT_TRUE(frames_until(h, [&] { return !t.running() && t.done() == 3 && t.markers.size() == 3; }));
  EXPECT_EQ(t.points(), 3);  // REPS once, Empowered at 2 betas, 1 seed
  EXPECT_EQ(SweepDirectory(dir).finished().size(), 3u);

  // More seeds: a new sweep, cancelled at once (the click takes three frames, in which a point or
  // two may finish): the point running is written, no other starts, and the rest stays missing.
  h.state().sweep_request.seeds = 3;
  h.state().sweep_request.iterations = 10;
  h.click(h.at("tradeoff_start"));
  ASSERT_TRUE(t.running());
  const fs::path dir2 = *t.dir();
  EXPECT_NE(dir2, dir);
  h.click(h.at("tradeoff_cancel"));
  ASSERT_TRUE(frames_until(h, [&] { return !t.running(); }));
  const SweepDirectory sweep(dir2);
  const std::size_t written = sweep.finished().size();
  EXPECT_LT(written, 9u);
  EXPECT_TRUE(sweep.locks().empty());
  ASSERT_TRUE(frames_until(h, [&] { return t.points() == 9 && t.done() == static_cast<int>(written); }));
  // Start again with the same request: the same directory, its finished points skipped.
  h.click(h.at("tradeoff_start"));
  EXPECT_EQ(*t.dir(), dir2);
  ASSERT_TRUE(frames_until(h, [&] { return !t.running() && t.done() == 9; }));
  EXPECT_EQ(sweep.finished().size(), 9u);
  bool skipped = false;
  for (const auto& l : h.state().log) {
    skipped = skipped || l.text.find(std::to_string(9 - written) + " point" + (9 - written == 1 ? "" : "s") + " run, " +
                                     std::to_string(written) + " already finished") != std::string::npos;
  }
  EXPECT_TRUE(skipped);
}

}  // namespace
}  // namespace es::studio::testing
