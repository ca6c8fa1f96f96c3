// The app's pure logic: obstacle editing, the rank view's order and events, frame statistics,
// run-directory export from a snapshot, the realised-KL status beside epsilon.
#include <gtest/gtest.h>

#include "engine/core/error.hpp"
#include "ui/studio/frame_stats.hpp"
#include "ui/studio/kl_status.hpp"
#include "ui/studio/rank_state.hpp"
#include "ui/studio/reacher_editor.hpp"
#include "ui/studio/run_export.hpp"

namespace es::studio {
namespace {

nlohmann::json reacher_options() {
  return {{"target", {4.5, 0.0}}, {"obstacles", nlohmann::json::array()}};
}

TEST(KlStatus, ShowsTheRealisedKlInUnitsOfEpsilonAndWarnsPastTenEpsilon) {
  const KlStatus none = kl_status(std::nullopt, 0.5);
  EXPECT_FALSE(none.warn);
  EXPECT_EQ(none.text, "realised KL: no update yet");
  const KlStatus inside = kl_status(4.9, 0.5);
  EXPECT_EQ(inside.text, "realised KL 4.9 = 9.8 \xce\xb5");
  EXPECT_FALSE(inside.warn);
  EXPECT_TRUE(inside.warning.empty());
  const KlStatus beyond = kl_status(5.1, 0.5);
  EXPECT_EQ(beyond.text, "realised KL 5.1 = 10.2 \xce\xb5");
  EXPECT_TRUE(beyond.warn);
  EXPECT_NE(beyond.warning.find("above 10"), std::string::npos);
  // The panel's one line: the same with or without a warning, but for its end.
  EXPECT_EQ(inside.line, inside.text);
  EXPECT_EQ(beyond.line, "realised KL 5.1 = 10.2 \xce\xb5, above 10 \xce\xb5");
  EXPECT_EQ(none.line, none.text);
  // The blow-up: a KL of millions at epsilon = 1.
  EXPECT_TRUE(kl_status(1965415.0, 1.0).warn);
  EXPECT_EQ(kl_status(1965415.0, 1.0).text, "realised KL 1.97e+06 = 1.97e+06 \xce\xb5");
  EXPECT_TRUE(kl_status(std::nan(""), 0.5).warn);
}

TEST(ReacherEditor, AddsDragsAndRemovesObstacles) {
  ReacherEditor ed;
  ed.sync(reacher_options());
  auto o = ed.press({2.0, 1.0}, SceneTool::kAddCircle, 0.01);
  ASSERT_TRUE(o);
  ASSERT_EQ((*o)["obstacles"].size(), 1u);
  EXPECT_EQ((*o)["obstacles"][0]["shape"], "circle");
  // A stale snapshot (without the obstacle) does not undo the edit in flight.
  ed.sync(reacher_options());
  ASSERT_EQ(ed.obstacles().size(), 1u);
  EXPECT_FALSE(ed.press({2.1, 1.0}, SceneTool::kSelect, 0.01));
  ed.drag({3.1, 0.5});
  o = ed.release();
  ASSERT_TRUE(o);
  EXPECT_NEAR((*o)["obstacles"][0]["center"][0].get<double>(), 3.0, 1e-12);
  EXPECT_NEAR((*o)["obstacles"][0]["center"][1].get<double>(), 0.5, 1e-12);
  o = ed.remove(0);
  ASSERT_TRUE(o);
  EXPECT_TRUE((*o)["obstacles"].empty());
}

TEST(ReacherEditor, MovesTheTarget) {
  ReacherEditor ed;
  ed.sync(reacher_options());
  EXPECT_EQ(ed.hit({4.5, 0.05}, 0.01), ReacherEditor::kTarget);
  ed.press({4.5, 0.0}, SceneTool::kSelect, 0.01);
  ed.drag({4.0, 1.0});
  const auto o = ed.release();
  ASSERT_TRUE(o);
  EXPECT_EQ((*o)["target"], nlohmann::json({4.0, 1.0}));
}

Snapshot snapshot_with_samples(int n) {
  Snapshot s;
  s.iteration = 3;
  s.outcome = "middle-joint";
  IterationResult r;
  r.outcomes.resize(n, 2);
  r.rewards.resize(n);
  for (int i = 0; i < n; ++i) {
    r.outcomes(i, 0) = 2.0 + 0.1 * i;
    r.outcomes(i, 1) = (i % 3) * 0.2;
    r.rewards[i] = -i;
  }
  s.last = std::make_shared<const IterationResult>(std::move(r));
  return s;
}

TEST(RankState, PicksReordersAndMakesEvents) {
  const Snapshot s = snapshot_with_samples(20);
  RankState rs;
  rs.pick(s, 6);
  ASSERT_EQ(rs.shown().size(), 6u);
  EXPECT_FALSE(rs.stale(s));
  const auto before = rs.shown();
  rs.mark_best(5);
  rs.mark_worst(0);
  rs.move(5, 0);  // the best one to the top; marks follow their rows
  EXPECT_EQ(rs.shown()[0], before[5]);
  EXPECT_EQ(rs.best(), 0);
  EXPECT_EQ(rs.worst(), 1);
  const RankingEvent e = rs.order_event();
  EXPECT_EQ(e.kind, RankingEvent::Kind::kOrder);
  ASSERT_EQ(e.outcomes.rows(), 6);
  EXPECT_EQ(e.outcomes.row(0), s.last->outcomes.row(before[5]));
  EXPECT_EQ(e.order, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  const auto bw = rs.best_worst_event();
  ASSERT_TRUE(bw);
  EXPECT_EQ(bw->best, 0);
  EXPECT_EQ(bw->worst, 1);
}

TEST(FrameStats, MedianAndPercentile) {
  FrameStats f;
  for (int i = 1; i <= 100; ++i) f.add(i);
  EXPECT_EQ(f.percentile(50), 50);
  EXPECT_EQ(f.percentile(95), 95);
  EXPECT_EQ(f.percentile(100), 100);
}

TEST(RunExport, NeedsAnIteration) {
  Snapshot s;
  EXPECT_THROW(experiment_result(s), InputError);
}

}  // namespace
}  // namespace es::studio
