#include "engine/tasks/reacher/link_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace es {
namespace {

TEST(LinkSweep, PosesAreTheChainsForwardKinematics) {
  Mat q(1, 3);
  q << std::numbers::pi / 2, -std::numbers::pi / 2, 0.0;  // up one link, then along +x
  const LinkPoses p = link_poses(q, 1.0);
  ASSERT_EQ(p.steps(), 0);
  ASSERT_EQ(p.links(), 3);
  EXPECT_NEAR(p.cx(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(p.cy(0, 0), 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(p.angle(0, 0), std::numbers::pi / 2);
  EXPECT_NEAR(p.cx(0, 1), 0.5, 1e-15);
  EXPECT_NEAR(p.cy(0, 1), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(p.angle(0, 1), 0.0);
  EXPECT_NEAR(p.cx(0, 2), 1.5, 1e-15);
  EXPECT_NEAR(p.cy(0, 2), 1.0, 1e-15);
}

// A stretched chain of 5 links of 1 m turned rigidly about its base from straight up to straight
// right in 100 steps: at step k it points at theta_k = pi/2 (1 - k/100). A circle of radius 0.26 at
// (2, 0) lies within 0.26 + 0.03 (the links' half thickness) + 0.01 (Box2D's polygon skin) of the
// chain's line when 2 sin(theta_k) < 0.30, which holds from k = 91 on (k = 90: 0.313, k = 91:
// 0.282), and contacts count the steps 0..99 at whose start a link overlaps: 9 of them.
TEST(LinkSweep, CountsTheStepsAtWhichALinkOverlapsAnObstacle) {
  const int T = 100, J = 5;
  Mat q = Mat::Zero(T + 1, J);
  for (int k = 0; k <= T; ++k) q(k, 0) = std::numbers::pi / 2 * (1.0 - static_cast<double>(k) / T);
  ReacherObstacle circle;
  circle.center = Eigen::Vector2d(2.0, 0.0);
  circle.radius = 0.26;
  ReacherTrace trace;
  const LinkSweep s = sweep_links(link_poses(q, 1.0), 1.0, 0.01, {circle}, &trace);
  EXPECT_EQ(s.contact_steps, 9);
  ASSERT_EQ(trace.contact_steps.size(), 9u);
  EXPECT_EQ(trace.contact_steps.front(), 92);  // recorded as the step reached, k + 1
  EXPECT_EQ(trace.contact_steps.back(), 100);

  // The trace holds the start and every step; the last points are Box2D's after the last step,
  // where the chain lies along +x.
  ASSERT_EQ(trace.joints.size(), static_cast<std::size_t>(T + 1));
  ASSERT_EQ(s.final_points.size(), static_cast<std::size_t>(J + 1));
  EXPECT_NEAR(trace.joints.front().back().y(), 5.0, 1e-5);
  for (int j = 0; j <= J; ++j) {
    EXPECT_NEAR(s.final_points[j].x(), j, 1e-5);
    EXPECT_NEAR(s.final_points[j].y(), 0.0, 1e-5);
  }

  // Without the obstacle, or with it out of the chain's reach, nothing touches.
  EXPECT_EQ(sweep_links(link_poses(q, 1.0), 1.0, 0.01, {}, nullptr).contact_steps, 0);
  circle.center = Eigen::Vector2d(6.0, 0.0);
  EXPECT_EQ(sweep_links(link_poses(q, 1.0), 1.0, 0.01, {circle}, nullptr).contact_steps, 0);
}

}  // namespace
}  // namespace es
