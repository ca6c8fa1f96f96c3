// Bullet world of the table tennis task: free flight and bounce restitution.
#include "engine/tasks/table_tennis/table_tennis_world.hpp"

#include <gtest/gtest.h>

namespace es {
namespace {

TableTennisOptions drag_free() {
  TableTennisOptions o;
  o.drag = 0.0;
  return o;
}

// With the racket parked far away, the ball's state after `steps` steps.
std::vector<BallState> fly(TableTennisWorld& world, const BallState& s0, int steps) {
  world.set_ball(s0);
  std::vector<BallState> path{s0};
  for (int k = 0; k < steps; ++k) {
    world.step();
    path.push_back(world.ball());
  }
  return path;
}

TEST(TableTennisWorld, BallFollowsTheDragFreeParabola) {
  const TableTennisOptions o = drag_free();
  TableTennisWorld world(o);
  const BallState s0{{-0.5, 0.2, 1.5}, {2.0, -0.5, 1.0}};
  const auto path = fly(world, s0, 300);
  for (std::size_t k = 0; k < path.size(); k += 30) {
    const double t = static_cast<double>(k) * o.dt;
    const Eigen::Vector3d exact = s0.position + t * s0.velocity - 0.5 * o.gravity * t * t * Eigen::Vector3d::UnitZ();
    // Semi-implicit Euler lags the parabola by g t dt / 2; the rest is float rounding.
    EXPECT_LT((path[k].position - exact).norm(), 0.5 * o.gravity * t * o.dt + 1e-4) << "t = " << t;
  }
}

TEST(TableTennisWorld, DragSlowsTheBallAsConfigured) {
  TableTennisOptions o;
  TableTennisWorld world(o);
  const BallState s0{{0.0, 0.0, 2.0}, {5.0, 0.0, 0.0}};
  const auto path = fly(world, s0, 1);
  // One step: dv = dt (-drag |v| v - g).
  EXPECT_NEAR(path[1].velocity.x(), 5.0 - o.dt * o.drag * 25.0, 1e-5);
}

// Drops the ball onto a surface and returns the measured restitution of the first bounce.
double measured_restitution(TableTennisWorld& world, const Eigen::Vector3d& start) {
  world.set_ball({start, Eigen::Vector3d::Zero()});
  BallState before = world.ball();
  for (int k = 0; k < 2000; ++k) {
    world.step();
    const BallState now = world.ball();
    if (now.velocity.z() > 0) {
      // Bullet's restitution acts on the velocity at the start of the contact step.
      return -now.velocity.z() / before.velocity.z();
    }
    before = now;
  }
  return -1.0;
}

TEST(TableTennisWorld, TableBounceHasTheConfiguredRestitution) {
  const TableTennisOptions o = drag_free();
  for (double e : {0.88, 0.92}) {
    TableTennisOptions oe = o;
    oe.table_restitution = e;
    TableTennisWorld world(oe);
    EXPECT_NEAR(measured_restitution(world, {0.6, 0.3, 1.2}), e, 1e-3) << "table restitution " << e;
  }
}

TEST(TableTennisWorld, RacketBounceHasTheConfiguredRestitution) {
  const TableTennisOptions o = drag_free();
  TableTennisWorld world(o);
  Eigen::Isometry3d racket = Eigen::Isometry3d::Identity();
  racket.translation() = Eigen::Vector3d(2.5, 0.0, 1.0);  // off the table, face up
  world.place_racket(racket);
  EXPECT_NEAR(measured_restitution(world, {2.5, 0.01, 1.4}), o.racket_restitution, 1e-3);
}

TEST(TableTennisWorld, ReportsTheBodiesTheBallTouches) {
  const TableTennisOptions o = drag_free();
  TableTennisWorld world(o);
  world.set_ball({{0.3, 0.0, 0.79}, {0.0, 0.0, -1.0}});
  bool table = false;
  for (int k = 0; k < 30; ++k) table |= world.step().table;
  EXPECT_TRUE(table);
  world.set_ball({{-0.1, 0.0, 0.85}, {3.0, 0.0, 0.0}});
  bool net = false;
  for (int k = 0; k < 60; ++k) net |= world.step().net;
  EXPECT_TRUE(net);
}

}  // namespace
}  // namespace es
