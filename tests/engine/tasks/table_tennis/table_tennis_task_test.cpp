// The table tennis task: imitation, reproducibility, outcome extraction and options.
#include "engine/tasks/table_tennis/table_tennis_task.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.hpp"
#include "engine/tasks/table_tennis/landing.hpp"
#include "engine/tasks/task_registry.hpp"

namespace es {
namespace {

const TableTennisTask& task() {
  static const TableTennisTask t{TableTennisOptions{}};
  return t;
}

TEST(TableTennisTask, ImitatedDmpReproducesTheDemonstration) {
  const HittingPlan& plan = task().plan();
  const JointTrajectory dmp = task().stroke(task().imitated_theta());
  const auto K = plan.demo.position.rows();
  ASSERT_GE(dmp.position.rows(), K);
  const Mat err = dmp.position.topRows(K) - plan.demo.position;
  EXPECT_LT(err.cwiseAbs().maxCoeff(), 5e-3);  // rad or m: a few mm at the racket
  // The hitting state, which decides the return, is met closely.
  EXPECT_LT((dmp.position.row(K - 1) - plan.demo.position.row(K - 1)).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT((dmp.velocity.row(K - 1) - plan.demo.velocity.row(K - 1)).cwiseAbs().maxCoeff(), 0.05);
}

TEST(TableTennisTask, LinearResponseEqualsTheDmp) {
  Rng rng(5);
  const Vec theta = task().initial_policy().sample(rng, 1).row(0).transpose();
  const Mat direct = task().stroke(theta).position;
  EXPECT_LT((task().stroke_positions(theta) - direct).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(TableTennisTask, InitialPolicyIsCentredOnTheImitation) {
  const Gaussian g = task().initial_policy();
  EXPECT_EQ(g.mean().size(), 18);
  EXPECT_LT((g.mean() - task().imitated_theta()).norm(), 1e-12);
  EXPECT_EQ(task().parameter_names().size(), 18u);
}

TEST(TableTennisTask, ImitatedStrokeReturnsTheBallOntoTheTable) {
  const Rollout r = task().rollout(task().imitated_theta(), 0, true);
  ASSERT_TRUE(r.valid) << r.warning;
  const auto& trace = std::any_cast<const TableTennisTrace&>(r.trace);
  EXPECT_TRUE(trace.hit);
  EXPECT_TRUE(trace.landed);
  EXPECT_LT(r.outcomes[2][0], kZoneNet);
  EXPECT_NEAR(r.outcomes[1][0], trace.landing_speed, 1e-12);
  EXPECT_GT(r.reward, 0.0);
  EXPECT_FALSE(trace.ball_path.empty());
  EXPECT_EQ(trace.ball_path.size(), trace.racket_poses.size());
  EXPECT_EQ(trace.ball_path.size(), trace.link_segments.size());
}

TEST(TableTennisTask, SameParametersAndSeedGiveIdenticalRollouts) {
  TableTennisOptions o;
  o.launch_position_noise = 0.02;
  o.launch_velocity_noise = 0.05;
  const TableTennisTask noisy(o);
  Rng rng(9);
  const Vec theta = noisy.initial_policy().sample(rng, 1).row(0).transpose();
  const Rollout a = noisy.rollout(theta, 42, false), b = noisy.rollout(theta, 42, true);
  EXPECT_EQ(a.reward, b.reward);
  for (std::size_t s = 0; s < a.outcomes.size(); ++s) EXPECT_EQ(a.outcomes[s], b.outcomes[s]);
  const Rollout c = noisy.rollout(theta, 43, false);
  EXPECT_NE(a.reward, c.reward);  // the seed drives the launcher noise
}

TEST(TableTennisTask, SharedServeFlightMatchesAFullSimulation) {
  // A negligible launcher noise switches the shared pre-stroke flight off.
  TableTennisOptions o;
  o.launch_velocity_noise = 1e-15;
  const TableTennisTask full(o);
  const Vec theta = task().imitated_theta();
  const Rollout shared = task().rollout(theta, 0, true), simulated = full.rollout(theta, 0, true);
  EXPECT_LT((shared.outcomes[0] - simulated.outcomes[0]).norm(), 1e-3);
  EXPECT_EQ(std::any_cast<const TableTennisTrace&>(shared.trace).ball_path.size(),
            std::any_cast<const TableTennisTrace&>(simulated.trace).ball_path.size());
}

TEST(TableTennisTask, BrokenParametersGiveAFinitePenalty) {
  Vec theta = task().imitated_theta();
  theta[3] = std::nan("");
  const Rollout r = task().rollout(theta, 0, false);
  EXPECT_FALSE(r.valid);
  EXPECT_FALSE(r.warning.empty());
  EXPECT_TRUE(std::isfinite(r.reward));
  for (const Vec& v : r.outcomes) EXPECT_TRUE(v.allFinite());
}

TEST(TableTennisTask, MissingTheBallScoresMinusTheClosestApproach) {
  Vec theta = task().imitated_theta();
  theta[1] += 0.5;  // base shifted 0.5 m sideways
  const Rollout r = task().rollout(theta, 0, true);
  ASSERT_TRUE(r.valid);
  EXPECT_FALSE(std::any_cast<const TableTennisTrace&>(r.trace).hit);
  EXPECT_LT(r.reward, 0.0);
  EXPECT_GT(r.reward, -1.0);
  EXPECT_EQ(r.outcomes[2][0], kZoneOut);
}

// A scripted ball: hit at step 1, then a straight descent through the table plane.
TEST(TableTennisLanding, ExtractsTheLandingFromAScriptedBall) {
  const TableTennisOptions o;
  LandingTracker tracker(o);
  const double plane = o.table_top() + o.ball_radius;
  const Eigen::Vector3d v(-4.0, 1.0, -2.0);
  const Eigen::Vector3d far(5, 5, 5);
  BallContacts none, racket;
  racket.racket = true;
  tracker.observe(0.001, {{1.7, 0.0, 1.0}, {-4, 0, 1}}, racket, far);
  ASSERT_TRUE(tracker.info().hit);
  // Passes through z = plane at (-0.8, 0.3) between two samples 1 cm apart.
  const Eigen::Vector3d at(-0.8, 0.3, plane);
  tracker.observe(0.5, {at - 0.004 * v, v}, none, far);
  EXPECT_FALSE(tracker.done());
  tracker.observe(0.51, {at + 0.006 * v, v}, none, far);
  ASSERT_TRUE(tracker.done());
  const LandingInfo& info = tracker.info();
  EXPECT_TRUE(info.landed);
  EXPECT_LT((info.landing_point - at).norm(), 1e-12);
  EXPECT_NEAR(info.landing_velocity.norm(), v.norm(), 1e-12);
  // x = -0.8 is the middle third of the opponent's half (0.913 m deep), y = 0.3 the +y third.
  EXPECT_EQ(landing_zone(o, info), 3 * 2 + 1);
  const double d = (Eigen::Vector2d(-0.8, 0.3) - o.target).norm();
  EXPECT_NEAR(landing_reward(o, info), o.reward_scale / (d + o.reward_offset), 1e-12);
}

TEST(TableTennisLanding, NetAndOffTableAreValidOutcomesWithLowerReward) {
  const TableTennisOptions o;
  const double plane = o.table_top() + o.ball_radius;
  BallContacts racket, net, none;
  racket.racket = true;
  net.net = true;
  const Eigen::Vector3d far(5, 5, 5), v(0, 0, -1);
  auto land = [&](const Eigen::Vector3d& at, bool touch_net) {
    LandingTracker t(o);
    t.observe(0.0, {{1.7, 0, 1}, v}, racket, far);
    t.observe(0.1, {at + Eigen::Vector3d(0, 0, 0.01), v}, touch_net ? net : none, far);
    t.observe(0.2, {at - Eigen::Vector3d(0, 0, 0.01), v}, none, far);
    return t.info();
  };
  const Eigen::Vector3d target(o.target.x(), o.target.y(), plane);
  const LandingInfo good = land(target, false);
  const LandingInfo in_net = land({0.05, 0.0, plane}, true);
  const LandingInfo off = land({o.target.x(), o.half_width() + 0.05, plane}, false);
  EXPECT_EQ(landing_zone(o, in_net), kZoneNet);
  EXPECT_EQ(landing_zone(o, off), kZoneOut);
  EXPECT_GT(landing_reward(o, good), 18.0);  // the paper's level for returns on target
  EXPECT_LT(landing_reward(o, in_net), landing_reward(o, good));
  EXPECT_LT(landing_reward(o, off), 0.6 * landing_reward(o, good));
  EXPECT_GT(landing_reward(o, off), 0.0);
}

TEST(TableTennisTask, RegisteredWithItsOutcomeSpaces) {
  const auto t = make_task("table-tennis", nlohmann::json::object());
  EXPECT_EQ(t->parameter_dim(), 18);
  EXPECT_EQ(t->outcome_index("landing-position"), 0);
  EXPECT_EQ(t->outcome_index("landing-speed"), 1);
  EXPECT_EQ(t->outcome_index("landing-zone"), 2);
  EXPECT_EQ(t->outcome_spaces()[2].classes(), 11);
  EXPECT_EQ(find_task("table-tennis").default_outcome(), "landing-position");
  // Options round-trip and reject typos.
  const auto o = TableTennisOptions::from_json(t->options());
  EXPECT_EQ(o.to_json(), t->options());
  EXPECT_THROW(TableTennisOptions::from_json({{"tabel_length", 2.0}}), InputError);
}

}  // namespace
}  // namespace es
