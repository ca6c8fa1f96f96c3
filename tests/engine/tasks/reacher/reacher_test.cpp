#include <gtest/gtest.h>

#include <numbers>

#include "engine/core/error.hpp"
#include "engine/tasks/reacher/reacher_task.hpp"
#include "engine/tasks/task_registry.hpp"

namespace es {
namespace {

// theta with zero forcing weights and the given goal angles.
Vec goal_only(const ReacherTask& task, const Vec& goal) {
  const int B = task.reacher_options().basis;
  Vec theta = Vec::Zero(task.parameter_dim());
  for (int j = 0; j < goal.size(); ++j) theta[j * (B + 1) + B] = goal[j];
  return theta;
}

TEST(Reacher, RewardAndOutcomeForAKnownJointTrajectory) {
  ReacherTask task{ReacherOptions{}};
  // Goal: base at -30 deg, then bends; the DMP settles there within 1 s.
  Vec goal(5);
  goal << -std::numbers::pi / 6, 0.2, 0.1, -0.1, 0.0;
  const Vec theta = goal_only(task, goal);
  const Rollout r = task.rollout(theta, 0, true);
  ASSERT_TRUE(r.valid);

  const JointTrajectory traj = task.joint_trajectory(theta);
  const Vec q_end = traj.position.row(traj.steps()).transpose();
  const auto fk = task.forward_kinematics(q_end);
  // Outcome = end of the third link, read back from Box2D.
  EXPECT_NEAR(r.outcomes[0][0], fk[3].x(), 1e-5);
  EXPECT_NEAR(r.outcomes[0][1], fk[3].y(), 1e-5);
  EXPECT_NEAR(r.outcomes[1][0], fk[5].x(), 1e-5);
  // The DMP is close to its goal at the last step.
  EXPECT_LT((q_end - goal).cwiseAbs().maxCoeff(), 5e-3);

  double action = 0;
  for (int k = 0; k < traj.steps(); ++k) action += traj.acceleration.row(k).squaredNorm() * 0.01;
  const double d2 = (fk[5] - Eigen::Vector2d(4.5, 0.0)).squaredNorm();
  EXPECT_NEAR(r.reward, -1e5 * d2 - 0.7 * action, 1e-3 * (1e5 * d2 + 0.7 * action));

  const auto& trace = std::any_cast<const ReacherTrace&>(r.trace);
  ASSERT_EQ(trace.joints.size(), 101u);
  EXPECT_NEAR(trace.joints.front()[5].y(), 5.0, 1e-6);  // starts straight up
  EXPECT_NEAR(trace.joints.front()[5].x(), 0.0, 1e-6);
}

TEST(Reacher, ObstacleContactIsPenalisedInTheReward) {
  ReacherOptions with;
  ReacherObstacle on_first_link;  // the first link starts through it
  on_first_link.center = Eigen::Vector2d(0.0, 0.5);
  with.obstacles.push_back(on_first_link);
  ReacherOptions without = with;
  without.obstacles.clear();
  const ReacherTask a{with}, b{without};
  Vec goal(5);
  goal << -0.6, 0.3, 0.2, -0.1, 0.1;
  const Vec theta = goal_only(a, goal);
  EXPECT_LT(a.rollout(theta, 0, false).reward, b.rollout(theta, 0, false).reward - 500);
}

TEST(Reacher, BetaUnitIsAStatedOption) {
  EXPECT_DOUBLE_EQ(ReacherTask(ReacherOptions{}).beta_unit(), 1e-3);
  EXPECT_DOUBLE_EQ(ReacherTask(ReacherOptions::from_json({{"beta_unit", 2.5}})).beta_unit(), 2.5);
  EXPECT_THROW(ReacherOptions::from_json({{"beta_unit", 0}}), InputError);
  EXPECT_THROW(ReacherOptions::from_json({{"reward_scale", 1000}}), InputError);  // gone: beta_unit replaces it
}

TEST(Reacher, ObstacleContactCostsAPenalty) {
  ReacherOptions with;
  ReacherObstacle o;
  o.center = Eigen::Vector2d(2.0, 0.0);
  o.radius = 0.3;
  with.obstacles.push_back(o);
  ReacherTask free_task{ReacherOptions{}}, blocked{with};
  Vec goal = Vec::Zero(5);  // sweeps from straight up to straight right, through (2, 0)
  const Vec theta = goal_only(free_task, goal);
  const Rollout a = free_task.rollout(theta, 0, false), b = blocked.rollout(theta, 0, true);
  EXPECT_LT(b.reward, a.reward - 1e3);
  EXPECT_FALSE(std::any_cast<const ReacherTrace&>(b.trace).contact_steps.empty());
}

TEST(Reacher, ZoneOutcomeIsTheGridCellOfTheMiddleJoint) {
  ReacherTask task{ReacherOptions{}};
  Vec goal(5);
  goal << -0.3, 0.1, 0.1, 0.0, 0.0;
  const Rollout r = task.rollout(goal_only(task, goal), 0, false);
  const Vec& mj = r.outcomes[0];
  const auto& o = task.reacher_options();
  const int cx =
      static_cast<int>((mj[0] - o.middle_joint_lo.x()) / (o.middle_joint_hi.x() - o.middle_joint_lo.x()) * 4);
  const int cy =
      static_cast<int>((mj[1] - o.middle_joint_lo.y()) / (o.middle_joint_hi.y() - o.middle_joint_lo.y()) * 4);
  EXPECT_EQ(static_cast<int>(r.outcomes[2][0]), cy * 4 + cx);
}

TEST(Reacher, NonFiniteParametersGiveAFinitePenalty) {
  ReacherTask task{ReacherOptions{}};
  Vec theta = Vec::Zero(30);
  theta[3] = std::nan("");
  const Rollout r = task.rollout(theta, 0, false);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(std::isfinite(r.reward));
}

TEST(Reacher, RejectsBadOptions) {
  EXPECT_THROW(make_task("reacher", {{"target", {1.0}}}), InputError);
  EXPECT_THROW(make_task("reacher", {{"no_such_option", 1}}), InputError);
  EXPECT_THROW(make_task("reacher", {{"obstacles", {{{"shape", "triangle"}}}}}), InputError);
  EXPECT_THROW(make_task("no-such-task", nlohmann::json::object()), InputError);
}

}  // namespace
}  // namespace es
