#pragma once
// The paper's planar reaching task (Sec. III-A) in Box2D: 5 links of 1 m with the base at the
// origin, starting straight up, no gravity, 100 steps of 10 ms, target on the right.
//
// theta (30 numbers) holds, joint after joint, the 5 DMP forcing weights and the goal angle of
// that joint: [w_0,0 .. w_0,4, g_0, w_1,0 .. g_1, ...]. Joint 0 is the base angle from the x
// axis, the others are relative angles.
//
// Reward (eq. of Sec. III-A, exact form used here):
//   R = -distance_cost * d^2 - action_cost * sum_{t=0}^{T-1} u_t^T u_t dt  -  obstacle_penalty * C
//   d    = |end effector at the last step - target| [m]
//   u_t  = the DMP's joint accelerations at step t [rad/s^2]; the sum times dt is the time
//          integral of the squared accelerations, which puts converged rewards at the paper's
//          scale (a few thousand) with its constants 1e5 and 0.7
//   C    = number of steps at which some link touches an obstacle
#include <nlohmann/json.hpp>

#include "engine/dmp/dmp.hpp"
#include "engine/tasks/planar_arm.hpp"
#include "engine/tasks/reacher/reacher_trace.hpp"
#include "engine/tasks/task.hpp"

namespace es {

struct ReacherOptions {
  int links = 5;
  double link_length = 1.0;
  int steps = 100;
  double dt = 0.01;
  int basis = 5;
  Eigen::Vector2d target{4.5, 0.0};
  double distance_cost = 1e5;
  double action_cost = 0.7;
  double obstacle_penalty = 1e3;
  // Reward units per unit of the paper's beta (Task::beta_unit): the learner maximises
  // J + beta * beta_unit * H_O. The paper gives neither the units of its action cost nor epsilon,
  // so this is measured, not derived: on Table I's setting (5 trials x 75 iterations x 50
  // samples, epsilon 0.5, seed 1) beta_unit = 1 makes the paper's beta = 100, 1000, 10000 give
  // outcome entropies -3.6, -1.2, 0.6 (the paper: -11.0, -8.7, -5.7) and at beta = 10000 a
  // reward 14 times REPS's, while 1e-3 gives -11.0, -8.0, -5.9 at rewards of REPS's order.
  double beta_unit = 1e-3;
  std::vector<ReacherObstacle> obstacles;
  int outcome_joint = 3;  // the "middle joint": end of the third link
  // Domain boxes of the continuous outcome spaces (the bounded outcome space of Sec. III).
  Eigen::Vector2d middle_joint_lo{1.5, -1.5}, middle_joint_hi{3.5, 1.5};
  Eigen::Vector2d end_effector_lo{3.5, -1.0}, end_effector_hi{5.5, 1.0};
  int zone_cells = 4;  // middle-joint-zone: zone_cells x zone_cells grid over the domain + "outside"
  // Initial search distribution: independent Gaussians around these means.
  Vec initial_goal;  // default: all zero (arm stretched along +x)
  double initial_goal_std = 0.2;
  double initial_weight_std = 20.0;

  static ReacherOptions from_json(const nlohmann::json& j);
  nlohmann::json to_json() const;
};

// One obstacle of the reacher's "obstacles" option, both ways; parsing rejects unknown keys and
// bad shapes with a message naming `context`.
ReacherObstacle obstacle_from_json(const nlohmann::json& j, const std::string& context);
nlohmann::json obstacle_to_json(const ReacherObstacle& o);

class ReacherTask final : public Task {
 public:
  explicit ReacherTask(ReacherOptions options);

  std::string name() const override { return "reacher"; }
  int parameter_dim() const override { return options_.links * (options_.basis + 1); }
  std::vector<std::string> parameter_names() const override;
  Gaussian initial_policy() const override;
  const std::vector<OutcomeSpace>& outcome_spaces() const override { return spaces_; }
  Rollout rollout(const Vec& theta, std::uint64_t seed, bool keep_trace) const override;
  nlohmann::json options() const override { return options_.to_json(); }
  double beta_unit() const override { return options_.beta_unit; }

  const ReacherOptions& reacher_options() const { return options_; }
  // The DMP joint trajectory for theta (relative joint angles).
  JointDmpLayout layout() const { return {options_.links, options_.basis}; }
  JointTrajectory joint_trajectory(const Vec& theta) const;
  // Joint positions (base, end of link 1, ..., end effector) for relative joint angles q.
  std::vector<Eigen::Vector2d> forward_kinematics(const Vec& q) const;

 private:
  ReacherOptions options_;
  Dmp dmp_;
  Vec start_;
  Vec link_lengths_;  // every link options_.link_length long
  std::vector<OutcomeSpace> spaces_;
};

}  // namespace es
