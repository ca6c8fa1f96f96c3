#pragma once
// Outcome extraction: watches the simulated ball step by step and records the hit, the point
// and velocity where the returned ball first enters the table plane (its centre descends
// through z = table top + radius, i.e. its lowest point reaches the plane of the table top;
// linear interpolation between steps), whether it touched the net, and for strokes that miss,
// the minimum racket-ball distance.
//
// Reward (the paper's "inversely proportional to the distance", Sec. III-B):
//   d = |landing point (x, y) - target|                                     [m]
//   R = reward_scale / (d + reward_offset)        return lands on the opponent's half
//   R = miss_factor * reward_scale / (d + reward_offset)   net, own half, off the table, or
//                                                  never reaching the plane (d from the ball's
//                                                  last position)
//   R = -min_t |ball centre - racket centre|      the racket never touches the ball
// With the defaults (3.64 / (d + 0.2)) a return on the target scores 18.2, the paper's level
// for good returns; one 0.3 m off scores 7.3.
//
// Outcomes (table_tennis_task.cpp): landing-position is the (x, y) where the returned ball enters
// the table plane. A stroke without a landing (the racket missed the ball, or the episode ended
// before the ball came down) has as its outcome the ball's last (x, y); like every continuous
// outcome it is then projected into its space's bounded domain box by the learner
// (bounded_outcome), so the update, the metrics and the files see the same point: a missed
// ball, which flies on past the robot, sits on the box's border behind the robot's edge. Its
// landing-speed is 0 and its landing-zone "out".
#include <Eigen/Core>

#include "engine/tasks/table_tennis/ball_flight.hpp"
#include "engine/tasks/table_tennis/table_tennis_options.hpp"
#include "engine/tasks/table_tennis/table_tennis_world.hpp"

namespace es {

struct LandingInfo {
  bool hit = false;
  double hit_time = 0.0;
  Eigen::Vector3d hit_point = Eigen::Vector3d::Zero();
  bool landed = false;        // entered the table plane after the hit
  double landing_time = 0.0;  // since the serve [s], interpolated like the point
  Eigen::Vector3d landing_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d landing_velocity = Eigen::Vector3d::Zero();
  bool net = false;  // touched the net after the hit
  double min_racket_distance = 1e9;
  Eigen::Vector3d last_ball = Eigen::Vector3d::Zero();
};

class LandingTracker {
 public:
  explicit LandingTracker(const TableTennisOptions& o);
  // The ball after a step that ended at time t, that step's contacts, and the racket centre.
  void observe(double t, const BallState& ball, const BallContacts& contacts, const Eigen::Vector3d& racket_centre);
  // The outcome is known: the returned ball entered the table plane, or hit the floor.
  bool done() const { return done_; }
  const LandingInfo& info() const { return info_; }

 private:
  double plane_z_;
  LandingInfo info_;
  BallState previous_;
  double previous_time_ = 0.0;
  bool has_previous_ = false, done_ = false;
};

// Landing zones: 3 x 3 grid over the opponent's half (index = 3 * row across y + column along
// x, column 0 at the far end), then "net", then "out" (everything else, misses included).
constexpr int kZoneNet = 9, kZoneOut = 10;
int landing_zone(const TableTennisOptions& o, const LandingInfo& info);
bool on_opponent_half(const TableTennisOptions& o, const Eigen::Vector3d& p);
double landing_reward(const TableTennisOptions& o, const LandingInfo& info);

}  // namespace es
