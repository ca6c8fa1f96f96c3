#pragma once
// The hand-coded player after Muelling et al. that demonstrates the stroke the DMPs imitate:
//  1. predict the incoming ball (analytic drag model with a table bounce),
//  2. take the point where it crosses the virtual hitting plane x = hitting_plane_x after its
//     bounce on the robot's half as the hitting point, with incoming velocity I,
//  3. choose the outgoing velocity O of a drag flight from there to `player_aim` on the
//     opponent's court in `player_flight_time`,
//  4. the mirror law gives the racket normal n = (O - I)/|O - I| and velocity
//     V = ((O + e I).n / (1 + e)) n, with the racket centre (r_ball + half thickness) behind the
//     hitting point along n, so that ball and racket just touch at the hitting time,
//  5. inverse kinematics gives the hitting joint state (q_hit, qdot_hit), and
//  6. a quintic polynomial in joint space goes from rest (zero velocity and acceleration) at
//     t_hit - movement_duration to (q_hit, qdot_hit, zero acceleration) at t_hit.
#include <string>

#include "engine/dmp/dmp.hpp"
#include "engine/tasks/table_tennis/ball_flight.hpp"
#include "engine/tasks/table_tennis/robot_arm.hpp"
#include "engine/tasks/table_tennis/table_tennis_options.hpp"

namespace es {

struct HittingPlan {
  double hit_time = 0.0, start_time = 0.0;  // since the serve [s]
  Eigen::Vector3d hit_point, incoming, outgoing;
  Eigen::Vector3d racket_normal, racket_velocity, racket_centre;
  Vec q_rest, q_hit, qdot_hit;
  JointTrajectory demo;  // sampled at options.dt from start_time to hit_time
  double ik_error = 0.0;
};

// Throws InputError (naming the failing stage) when the serve cannot be returned.
HittingPlan plan_stroke(const TableTennisOptions& o, const RobotArm& arm, const BallState& serve);

// Quintic from (q0, 0, 0) at t = 0 to (q1, qd1, 0) at t = duration, sampled every dt.
JointTrajectory quintic_joint_trajectory(const Vec& q0, const Vec& q1, const Vec& qd1, double duration, double dt);

}  // namespace es
