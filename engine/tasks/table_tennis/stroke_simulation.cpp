#include "engine/tasks/table_tennis/stroke_simulation.hpp"

#include <algorithm>
#include <cmath>

#include "engine/tasks/table_tennis/table_tennis_world.hpp"

namespace es {
namespace {
// A ball farther than this from the table centre has left the world: the simulation went wrong.
constexpr double kWorldRadius = 10.0;
}  // namespace

StrokeResult simulate_stroke(const TableTennisOptions& o, const RobotArm& arm, const BallState& ball0, int first_step,
                             const JointSchedule& joints, double miss_time, TableTennisTrace* trace) {
  StrokeResult res;
  Vec q(kRobotJoints);
  TableTennisWorld world(o);
  world.set_ball(ball0);
  joints(first_step, q);
  world.place_racket(arm.forward_kinematics(q).racket);
  LandingTracker tracker(o);

  int sample_every = 1;
  auto record = [&](const Eigen::Vector3d& ball, const Eigen::Isometry3d& racket) {
    trace->ball_path.push_back(ball);
    trace->link_segments.push_back(arm.link_segments(q, o.racket_radius));
    trace->racket_poses.push_back(racket);
  };
  if (trace) {
    sample_every = std::max(1, static_cast<int>(std::lround(trace->dt / o.dt)));
    trace->dt = sample_every * o.dt;
    if (first_step == 0) record(ball0.position, arm.forward_kinematics(q).racket);
  }

  const int max_steps = static_cast<int>(std::lround(o.max_duration / o.dt));
  const int miss_step = static_cast<int>(std::lround(miss_time / o.dt));
  for (int n = first_step + 1; n <= max_steps; ++n) {
    joints(n, q);
    const Eigen::Isometry3d racket = arm.forward_kinematics(q).racket;
    world.move_racket(racket);
    const BallContacts contacts = world.step();
    const BallState ball = world.ball();
    res.steps = n;
    res.ball = ball;
    if (!ball.position.allFinite() || !ball.velocity.allFinite()) {
      res.valid = false;
      res.warning = "the ball's state became non-finite";
      break;
    }
    if (ball.position.norm() > kWorldRadius) {
      res.valid = false;
      res.warning = "the ball left the world";
      break;
    }
    tracker.observe(n * o.dt, ball, contacts, racket.translation());
    if (trace && n % sample_every == 0) record(ball.position, racket);
    if (tracker.done() || (!tracker.info().hit && n >= miss_step)) break;
  }
  res.info = tracker.info();

  if (trace) {
    const LandingInfo& info = res.info;
    trace->racket_radius = o.racket_radius;
    trace->ball_radius = o.ball_radius;
    trace->table_length = o.table_length;
    trace->table_width = o.table_width;
    trace->table_height = o.table_height;
    trace->net_height = o.net_height;
    trace->hit = info.hit;
    trace->hit_time = info.hit_time;
    trace->hit_point = info.hit_point;
    trace->landed = info.landed;
    trace->landing_time = info.landing_time;
    trace->net = info.net;
    trace->landing_point = info.landing_point;
    trace->landing_speed = info.landing_velocity.norm();
    trace->landing_zone = landing_zone(o, info);
    trace->target = Eigen::Vector3d(o.target.x(), o.target.y(), o.table_top());
  }
  return res;
}

}  // namespace es
