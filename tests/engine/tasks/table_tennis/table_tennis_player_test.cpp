// Robot kinematics, mirror law and the hand-coded player of the table tennis task.
#include <gtest/gtest.h>

#include "engine/core/rng.hpp"
#include "engine/tasks/table_tennis/hand_coded_player.hpp"
#include "engine/tasks/table_tennis/inverse_kinematics.hpp"
#include "engine/tasks/table_tennis/landing.hpp"
#include "engine/tasks/table_tennis/launcher.hpp"
#include "engine/tasks/table_tennis/mirror_law.hpp"
#include "engine/tasks/table_tennis/stroke_simulation.hpp"
#include "engine/tasks/table_tennis/table_tennis_world.hpp"

namespace es {
namespace {

TEST(TableTennisMirrorLaw, InversionReturnsTheWantedVelocity) {
  const Eigen::Vector3d incoming(3.0, -0.6, -1.5), outgoing(-3.5, 0.4, 3.2);
  const RacketState r = racket_for_return(incoming, outgoing, 0.78);
  EXPECT_NEAR(r.normal.norm(), 1.0, 1e-12);
  EXPECT_LT((mirror_law(incoming, r.normal, r.velocity, 0.78) - outgoing).norm(), 1e-12);
}

TEST(TableTennisMirrorLaw, BulletRacketAtAKnownPoseAndVelocityFollowsIt) {
  TableTennisOptions o;
  o.drag = 0.0;
  o.gravity = 0.0;
  TableTennisWorld world(o);
  // Racket off the table, its face tilted towards -x and up, moving along (-1, 0.2, 0.4) m/s.
  const Eigen::Vector3d n = Eigen::Vector3d(-1.0, 0.1, 0.3).normalized();
  const Eigen::Vector3d V(-1.0, 0.2, 0.4);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(2.0, 0.0, 1.2);
  world.place_racket(pose);
  // The ball comes in on a line through the racket centre, 30 ms before reaching it.
  const Eigen::Vector3d I(3.0, -0.5, -0.8);
  world.set_ball({pose.translation() - 0.03 * I, I});
  bool touched = false;
  for (int k = 0; k < 200 && !touched; ++k) {
    pose.translation() += V * o.dt;
    world.move_racket(pose);
    touched = world.step().racket;
  }
  ASSERT_TRUE(touched);
  for (int k = 0; k < 5; ++k) {
    pose.translation() += V * o.dt;
    world.move_racket(pose);
    world.step();
  }
  const Eigen::Vector3d expected = mirror_law(I, n, V, o.ball_restitution * o.racket_restitution);
  EXPECT_LT((world.ball().velocity - expected).norm(), 0.01 * expected.norm())
      << "measured " << world.ball().velocity.transpose() << " expected " << expected.transpose();
}

TEST(TableTennisRobot, JacobianMatchesFiniteDifferences) {
  const RobotArm arm;
  Rng rng(7);
  const Vec q = arm.rest_posture() + 0.3 * rng.normal_vector(kRobotJoints);
  const RobotJacobian j = arm.jacobian(q);
  const Eigen::Isometry3d p0 = arm.forward_kinematics(q).racket;
  for (int i = 0; i < kRobotJoints; ++i) {
    Vec dq = q;
    dq[i] += 1e-6;
    const Eigen::Isometry3d p1 = arm.forward_kinematics(dq).racket;
    const Eigen::Vector3d v = (p1.translation() - p0.translation()) / 1e-6;
    const Eigen::AngleAxisd w(p1.linear() * p0.linear().transpose());
    EXPECT_LT((v - j.block<3, 1>(0, i)).norm(), 1e-5) << "joint " << i;
    EXPECT_LT((w.axis() * w.angle() / 1e-6 - j.block<3, 1>(3, i)).norm(), 1e-4) << "joint " << i;
  }
}

TEST(TableTennisRobot, ForwardAndInverseKinematicsRoundTrip) {
  const RobotArm arm;
  Rng rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    const Vec q = arm.rest_posture() + 0.25 * rng.normal_vector(kRobotJoints);
    const Eigen::Isometry3d racket = arm.forward_kinematics(q).racket;
    const IkResult ik = solve_racket_ik(arm, racket.translation(), racket.linear().col(2), arm.rest_posture());
    ASSERT_TRUE(ik.converged) << "trial " << trial << " error " << ik.position_error;
    const Eigen::Isometry3d back = arm.forward_kinematics(ik.q).racket;
    EXPECT_LT((back.translation() - racket.translation()).norm(), 1e-6);
    EXPECT_GT(back.linear().col(2).dot(racket.linear().col(2)), 1.0 - 1e-9);
  }
}

TEST(TableTennisRobot, JointVelocityGivesTheRacketVelocity) {
  const RobotArm arm;
  const Vec q = arm.rest_posture();
  const Eigen::Vector3d v(-1.5, 0.3, 0.5);
  const Vec qd = racket_joint_velocity(arm, q, v);
  const Eigen::Matrix<double, 6, 1> twist = arm.jacobian(q) * qd;
  EXPECT_LT((twist.head<3>() - v).norm(), 1e-3);
  EXPECT_LT(twist.tail<3>().norm(), 1e-3);
}

TEST(TableTennisPlayer, DemonstrationReturnsTheNominalBallOntoTheOpponentsHalf) {
  const TableTennisOptions o;
  const RobotArm arm;
  const HittingPlan plan = plan_stroke(o, arm, nominal_serve(o));
  EXPECT_GT(plan.hit_point.x(), o.half_length());
  const int start = static_cast<int>(std::lround(plan.start_time / o.dt));
  const auto last = plan.demo.position.rows() - 1;
  const JointSchedule demo = [&](int step, Vec& q) {
    const auto k = std::clamp<Eigen::Index>(step - start, 0, last);
    if (step - start <= last) {
      q = plan.demo.position.row(k).transpose();
    } else {  // keep the hitting velocity through the contact
      q = plan.demo.position.row(last).transpose() + (step - start - last) * o.dt * plan.qdot_hit;
    }
  };
  const StrokeResult res = simulate_stroke(o, arm, nominal_serve(o), 0, demo, plan.hit_time + 0.3, nullptr);
  ASSERT_TRUE(res.valid) << res.warning;
  ASSERT_TRUE(res.info.hit);
  EXPECT_NEAR(res.info.hit_time, plan.hit_time, 0.01);
  ASSERT_TRUE(res.info.landed);
  EXPECT_FALSE(res.info.net);
  EXPECT_TRUE(on_opponent_half(o, res.info.landing_point));
  // The player aimed at the court centre; Bullet's ball follows the prediction closely.
  EXPECT_LT((res.info.landing_point.head<2>() - o.player_aim).norm(), 0.1);
}

}  // namespace
}  // namespace es
