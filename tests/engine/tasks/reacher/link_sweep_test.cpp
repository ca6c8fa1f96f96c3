#include "engine/tasks/reacher/link_sweep.hpp"

#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

#include "engine/tasks/reacher/reacher_task.hpp"

namespace es {
namespace {

// The reference sweep_links must match bit for bit: a Box2D world in which the links, kinematic
// bodies with their box fixtures, are stepped through every pose, and the obstacles are dynamic
// sensors whose contacts the world updates (the reacher's code before it called b2TestOverlap
// itself). It also counts two obstacles that overlap each other, which sweep_links does not: the
// comparison keeps its obstacles apart.
LinkSweep world_sweep(const LinkPoses& poses, double L, double dt, const std::vector<ReacherObstacle>& obstacles,
                      ReacherTrace* trace) {
  const int J = poses.links(), T = poses.steps();
  auto link_pose = [&](int k, int link, b2Vec2& centre, float& angle) {
    centre.Set(static_cast<float>(poses.cx(k, link)), static_cast<float>(poses.cy(k, link)));
    angle = static_cast<float>(poses.angle(k, link));
  };
  b2World world(b2Vec2(0.0f, 0.0f));
  std::vector<b2Body*> links(J);
  for (int j = 0; j < J; ++j) {
    b2BodyDef def;
    def.type = b2_kinematicBody;
    link_pose(0, j, def.position, def.angle);
    links[j] = world.CreateBody(&def);
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(0.5 * L), 0.03f);
    b2FixtureDef fd;
    fd.shape = &box;
    fd.isSensor = true;
    links[j]->CreateFixture(&fd);
  }
  for (const ReacherObstacle& o : obstacles) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position.Set(static_cast<float>(o.center.x()), static_cast<float>(o.center.y()));
    def.angle = static_cast<float>(o.angle);
    b2Body* body = world.CreateBody(&def);
    b2FixtureDef fd;
    b2CircleShape circle;
    b2PolygonShape box;
    if (o.shape == ReacherObstacle::Shape::kCircle) {
      circle.m_radius = static_cast<float>(o.radius);
      fd.shape = &circle;
    } else {
      box.SetAsBox(static_cast<float>(o.half_extents.x()), static_cast<float>(o.half_extents.y()));
      fd.shape = &box;
    }
    fd.isSensor = true;
    body->CreateFixture(&fd);
  }
  auto points = [&] {
    std::vector<Eigen::Vector2d> pts;
    const b2Vec2 base = links[0]->GetWorldPoint(b2Vec2(static_cast<float>(-0.5 * L), 0.0f));
    pts.emplace_back(base.x, base.y);
    for (int j = 0; j < J; ++j) {
      const b2Vec2 e = links[j]->GetWorldPoint(b2Vec2(static_cast<float>(0.5 * L), 0.0f));
      pts.emplace_back(e.x, e.y);
    }
    return pts;
  };
  if (trace) trace->joints.push_back(points());
  LinkSweep out;
  for (int k = 0; k < T; ++k) {
    for (int j = 0; j < J; ++j) {
      b2Vec2 c0, c1;
      float a0, a1;
      link_pose(k, j, c0, a0);
      link_pose(k + 1, j, c1, a1);
      links[j]->SetTransform(c0, a0);
      links[j]->SetLinearVelocity(
          b2Vec2((c1.x - c0.x) / static_cast<float>(dt), (c1.y - c0.y) / static_cast<float>(dt)));
      links[j]->SetAngularVelocity((a1 - a0) / static_cast<float>(dt));
    }
    world.Step(static_cast<float>(dt), 1, 1);
    bool touching = false;
    for (b2Contact* c = world.GetContactList(); c; c = c->GetNext()) touching = touching || c->IsTouching();
    if (touching) {
      ++out.contact_steps;
      if (trace) trace->contact_steps.push_back(k + 1);
    }
    if (trace) trace->joints.push_back(points());
  }
  out.final_points = points();
  return out;
}

bool same_bits(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::memcmp(a[i].data(), b[i].data(), sizeof(double) * 2) != 0) return false;
  }
  return true;
}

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

// Reacher trajectories from the DMP (still, ordinary and wild parameters: a still arm lets Box2D put
// its links to sleep, a wild one reaches Box2D's per-step translation and rotation limits) among
// up to three circles and boxes kept apart: contacts and final points are the reference world's to
// the bit, and so are the final points from the last two poses alone.
TEST(LinkSweep, MatchesAWorldSteppedThroughEveryPoseBitForBit) {
  const ReacherTask task(ReacherOptions{});
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  int rollouts_with_contacts = 0, capped_steps = 0;
  for (int i = 0; i < 300; ++i) {
    const double scale = i % 3 == 0 ? 0.0 : i % 3 == 1 ? 30.0 : 600.0;
    Vec theta = task.initial_policy().mean();
    for (Eigen::Index d = 0; d < theta.size(); ++d) theta[d] += scale * uniform(rng) * normal(rng);
    const Mat q = task.joint_trajectory(theta).position;
    std::vector<ReacherObstacle> obstacles;
    for (int o = 0; o < i % 4; ++o) {
      ReacherObstacle ob;
      ob.shape = uniform(rng) < 0.5 ? ReacherObstacle::Shape::kCircle : ReacherObstacle::Shape::kBox;
      ob.center = Eigen::Vector2d(10.0 * uniform(rng) - 5.0, 10.0 * uniform(rng) - 5.0);
      ob.radius = 0.05 + 0.5 * uniform(rng);
      ob.half_extents = Eigen::Vector2d(0.05 + 0.4 * uniform(rng), 0.05 + 0.4 * uniform(rng));
      ob.angle = 6.0 * uniform(rng);
      bool apart = true;
      for (const ReacherObstacle& other : obstacles) apart = apart && (other.center - ob.center).norm() > 1.5;
      if (apart) obstacles.push_back(ob);
    }
    const LinkPoses poses = link_poses(q, 1.0);
    ReacherTrace trace, world_trace;
    const LinkSweep traced = sweep_links(poses, 1.0, 0.01, obstacles, &trace);
    const LinkSweep world_traced = world_sweep(poses, 1.0, 0.01, obstacles, &world_trace);
    const LinkSweep plain = sweep_links(poses, 1.0, 0.01, obstacles, nullptr);
    ASSERT_EQ(plain.contact_steps, world_traced.contact_steps) << "trajectory " << i;
    ASSERT_EQ(traced.contact_steps, world_traced.contact_steps) << "trajectory " << i;
    ASSERT_EQ(trace.contact_steps, world_trace.contact_steps) << "trajectory " << i;
    ASSERT_TRUE(same_bits(plain.final_points, world_traced.final_points)) << "trajectory " << i;
    ASSERT_TRUE(same_bits(traced.final_points, world_traced.final_points)) << "trajectory " << i;
    ASSERT_EQ(trace.joints.size(), world_trace.joints.size());
    ASSERT_TRUE(same_bits(trace.joints.back(), world_traced.final_points)) << "trajectory " << i;
    // The trace draws the poses themselves. The world's points are them in float (angles of wild
    // samples reach tens of radians, whose float steps are 1e-6 rad), except after a step in
    // which some link moves more than Box2D lets a body move in one step (2 m, a quarter turn),
    // where they stop short.
    for (std::size_t k = 0; k < trace.joints.size(); ++k) {
      ASSERT_EQ(trace.joints[k].size(), world_trace.joints[k].size());
      bool capped = false;
      for (int j = 0; k > 0 && j < poses.links(); ++j) {
        const Eigen::Index now = static_cast<Eigen::Index>(k), before = now - 1;
        const double moved = std::hypot(poses.cx(now, j) - poses.cx(before, j), poses.cy(now, j) - poses.cy(before, j));
        const double turned = std::abs(poses.angle(now, j) - poses.angle(before, j));
        capped = capped || moved > 0.99 * b2_maxTranslation || turned > 0.99 * b2_maxRotation;
      }
      capped_steps += capped;
      for (std::size_t j = 0; !capped && j < trace.joints[k].size(); ++j) {
        ASSERT_LT((trace.joints[k][j] - world_trace.joints[k][j]).norm(), 1e-4) << "trajectory " << i << ", step " << k;
      }
    }
    const LinkSweep last_two = sweep_links(link_poses(Mat(q.bottomRows(2)), 1.0), 1.0, 0.01, {}, nullptr);
    ASSERT_TRUE(same_bits(last_two.final_points, world_traced.final_points)) << "trajectory " << i;
    rollouts_with_contacts += world_traced.contact_steps > 0;
  }
  EXPECT_GT(rollouts_with_contacts, 50);  // the comparison saw contacts, not only free sweeps
  EXPECT_GT(capped_steps, 0);             // and steps at Box2D's limits
}

// Two obstacles that overlap each other, out of the chain's reach: no link touches anything. (A
// world of dynamic sensors reports their own overlap as a touching contact at every step.)
TEST(LinkSweep, ObstaclesOverlappingEachOtherAreNoContact) {
  Mat q = Mat::Zero(101, 5);
  ReacherObstacle a, b;
  a.center = Eigen::Vector2d(0.0, 3.0);
  b.center = Eigen::Vector2d(0.1, 3.0);
  EXPECT_EQ(sweep_links(link_poses(q, 1.0), 1.0, 0.01, {a, b}, nullptr).contact_steps, 0);
  EXPECT_EQ(world_sweep(link_poses(q, 1.0), 1.0, 0.01, {a, b}, nullptr).contact_steps, 100);
}

}  // namespace
}  // namespace es
