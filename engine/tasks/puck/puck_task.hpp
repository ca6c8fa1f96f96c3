#pragma once
// A puck struck across a table (top view, no gravity) in Box2D: a planar 3-link arm with its
// base at the origin and a paddle (a box fixed across the end of the last link) moves for the
// DMP's duration; a puck resting in front of it slides, once struck, until it stops or a time
// limit, inside the table's walls. A goal region (a strip across the table) lies beyond.
//
// theta (3 x (basis + 1) numbers) holds, joint after joint, the DMP forcing weights and the goal
// angle of that joint: [w_0,0 .. w_0,B-1, g_0, w_1,0 .. g_1, ...], like the reacher's. Joint 0 is
// the base angle from the x axis, the others relative angles. The arm starts folded (`start`) with
// the paddle behind the puck; the goal angles 0 stretch it along +x, through the puck.
//
// Reward:
//   R = -distance_cost * d^2 - action_cost * sum_{t=0}^{T-1} u_t^T u_t dt
//   d    = distance of the puck's final centre to the goal rectangle [m] (0 inside it)
//   u_t  = the DMP's joint accelerations at step t [rad/s^2] (as the reacher's)
//
// Table friction: Box2D's friction acts only between touching fixtures, and a table seen from
// above presses nothing onto the puck, so the table's drag is Box2D's linear damping c of the puck
// (dv/dt = -c v: a puck struck at v0 slides v0 / c metres; Box2D applies v /= 1 + c h per step).
// A linear drag, not Coulomb friction (constant deceleration), but what Box2D offers, and it makes
// the slide a smooth function of the strike. c = 3 1/s: the strikes the arm makes (puck speeds up
// to about 8 m/s; the initial mean policy's 7 m/s slides to x = 3.6) stop on the table, the goal
// (x in [2.4, 3.0]) takes strikes of 3.5-5.3 m/s, and a puck at 8 m/s falls below the stop speed
// of 0.01 m/s within ln(800) / 3 = 2.2 s, well inside the slide's limit of 6 s.
//
// The initial policy (goal std 0.2 rad, weight std 20) hits the puck in 79% of its samples and
// puts it in the goal in 4% (500 samples, seed 1).
#include <nlohmann/json.hpp>

#include "engine/dmp/dmp.hpp"
#include "engine/tasks/planar_arm.hpp"
#include "engine/tasks/puck/puck_trace.hpp"
#include "engine/tasks/task.hpp"

namespace es {

struct PuckOptions {
  static constexpr int kLinks = 3;
  Vec link_lengths = Vec::Constant(kLinks, 0.5);  // [m]
  Vec start;        // relative joint angles at t = 0; default (1.2, -2.4, 1.2): folded, paddle at (0.86, 0)
  int steps = 100;  // of the arm's movement (the DMP's duration is steps * dt)
  double dt = 0.01;
  int substeps = 2;  // Box2D steps per dt
  int basis = 5;
  Eigen::Vector2d paddle_half_extents{0.02, 0.1};  // along the last link, across it [m]
  double puck_radius = 0.05;
  Eigen::Vector2d puck_start{1.25, 0.0};
  double linear_damping = 3.0;                                   // [1/s], the table's drag (see above)
  double restitution = 0.8;                                      // paddle-puck and wall-puck
  double stop_speed = 0.01;                                      // [m/s]: the slide ends below it
  double max_slide_time = 6.0;                                   // [s] after the arm's movement
  Eigen::Vector2d table_lo{-0.25, -1.25}, table_hi{4.25, 1.25};  // walls [m]
  Eigen::Vector2d goal_lo{2.4, -0.75}, goal_hi{3.0, 0.75};       // goal rectangle, thirds along y
  double distance_cost = 1e3;                                    // per m^2
  double action_cost = 0.05;                                     // per (rad/s^2)^2 s
  // Reward units per unit of the paper's beta (Task::beta_unit): the learner maximises
  // J + beta * beta_unit * H_O. There is no paper table for this task, so it is picked for a
  // visible trade-off at the paper's betas 100, 1000, 10000, measured with
  // assets/presets/puck_table.json (final-position, epsilon 0.5, 3 trials x 60 iterations x 50
  // samples, seed 1; REPS: outcome entropy -12.8 nats, reward -102 +- 37):
  //   1e-2: entropies -2.6, -0.57, 0.19 nats at rewards -92, -150, -239 (beta 10000 covers the
  //         goal: outcome area 0.78 m^2 against the goal's 0.9)
  //   1e-1: -0.57, 0.19, 1.34 at -150, -239, -537 (beta 10000 spreads past the goal, 2.0 m^2)
  //   1e-3: beta 100 gives -5.4 nats at -86 (1e-2's beta 10): hardly more diverse than REPS.
  double beta_unit = 1e-2;
  // Initial search distribution: independent Gaussians around these means.
  Vec initial_goal;  // default: all zero (arm stretched along +x, through the puck)
  double initial_goal_std = 0.2;
  double initial_weight_std = 20.0;

  static PuckOptions from_json(const nlohmann::json& j);
  nlohmann::json to_json() const;
};

class PuckTask final : public Task {
 public:
  explicit PuckTask(PuckOptions options);

  std::string name() const override { return "puck"; }
  int parameter_dim() const override { return PuckOptions::kLinks * (options_.basis + 1); }
  std::vector<std::string> parameter_names() const override;
  Gaussian initial_policy() const override;
  const std::vector<OutcomeSpace>& outcome_spaces() const override { return spaces_; }
  Rollout rollout(const Vec& theta, std::uint64_t seed, bool keep_trace) const override;
  nlohmann::json options() const override { return options_.to_json(); }
  double beta_unit() const override { return options_.beta_unit; }

  const PuckOptions& puck_options() const { return options_; }
  // The DMP joint trajectory for theta (relative joint angles).
  JointDmpLayout layout() const { return {PuckOptions::kLinks, options_.basis}; }
  JointTrajectory joint_trajectory(const Vec& theta) const;
  // Joint positions (base, end of link 1, ..., paddle centre) for relative joint angles q.
  std::vector<Eigen::Vector2d> forward_kinematics(const Vec& q) const;
  // Class of the "goal-third" outcome space for a final puck position: 0, 1, 2 for the goal's
  // thirds from low to high y, 3 ("missed") outside the goal.
  int goal_third(const Eigen::Vector2d& p) const;
  // Distance of p to the goal rectangle (0 inside).
  double goal_distance(const Eigen::Vector2d& p) const;

 private:
  PuckOptions options_;
  Dmp dmp_;
  std::vector<OutcomeSpace> spaces_;
};

}  // namespace es
