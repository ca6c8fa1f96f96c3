#include "engine/dmp/dmp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace es {
namespace {

TEST(Dmp, ReachesItsGoalWithForcingWeights) {
  Dmp dmp(DmpConfig{.joints = 2, .basis = 5, .tau = 1.0, .duration = 1.0, .dt = 0.01});
  DmpParameters p;
  p.weights = Mat::Constant(2, 5, 100.0);
  p.goal = (Vec(2) << 1.0, -0.5).finished();
  const JointTrajectory t = dmp.rollout(p, Vec::Zero(2), 150);
  EXPECT_NEAR(t.position(150, 0), 1.0, 1e-3);
  EXPECT_NEAR(t.position(150, 1), -0.5, 1e-3);
  EXPECT_NEAR(t.velocity(150, 0), 0.0, 1e-2);
  EXPECT_DOUBLE_EQ(t.position(0, 0), 0.0);
  // The forcing term bends the path: it differs from the weightless one mid-way.
  p.weights.setZero();
  const JointTrajectory plain = dmp.rollout(p, Vec::Zero(2), 150);
  EXPECT_GT(std::abs(t.position(40, 0) - plain.position(40, 0)), 0.05);
}

TEST(Dmp, HittingVariantArrivesAtTheGoalWithTheGoalVelocity) {
  Dmp dmp(DmpConfig{.joints = 1, .basis = 5, .tau = 0.5, .duration = 0.5, .dt = 0.002, .substeps = 4});
  DmpParameters p;
  p.weights = Mat::Zero(1, 5);
  p.goal = Vec::Constant(1, 0.8);
  p.goal_velocity = Vec::Constant(1, 2.0);
  const JointTrajectory t = dmp.rollout(p, Vec::Zero(1), 250);  // t = 0.5 s = T
  EXPECT_NEAR(t.position(250, 0), 0.8, 0.02);
  EXPECT_NEAR(t.velocity(250, 0), 2.0, 0.05);
}

TEST(Dmp, ImitationReproducesADemonstration) {
  Dmp dmp(DmpConfig{.joints = 2,
                    .basis = 20,
                    .tau = 1.0,
                    .duration = 1.0,
                    .dt = 0.01,
                    .substeps = 10,
                    .alpha_z = 25.0,
                    .scale = ForcingScale::kAmplitude});
  // A minimum-jerk-like demonstration with a bump.
  JointTrajectory demo;
  demo.dt = 0.01;
  const int K = 100;
  demo.position.resize(K + 1, 2);
  demo.velocity.resize(K + 1, 2);
  demo.acceleration.resize(K + 1, 2);
  for (int k = 0; k <= K; ++k) {
    const double s = k / static_cast<double>(K);
    const double b = 10 * s * s * s - 15 * s * s * s * s + 6 * s * s * s * s * s;
    const double db = (30 * s * s - 60 * s * s * s + 30 * s * s * s * s);
    const double ddb = (60 * s - 180 * s * s + 120 * s * s * s);
    demo.position.row(k) << 1.2 * b, -0.7 * b + 0.2 * std::sin(std::numbers::pi * s);
    demo.velocity.row(k) << 1.2 * db, -0.7 * db + 0.2 * std::numbers::pi * std::cos(std::numbers::pi * s);
    demo.acceleration.row(k) << 1.2 * ddb,
        -0.7 * ddb - 0.2 * std::numbers::pi * std::numbers::pi * std::sin(std::numbers::pi * s);
  }
  const DmpParameters p = dmp.imitate(demo, false);
  const JointTrajectory t = dmp.rollout(p, demo.position.row(0).transpose(), K);
  EXPECT_LT((t.position - demo.position).cwiseAbs().maxCoeff(), 0.02);
}

}  // namespace
}  // namespace es
