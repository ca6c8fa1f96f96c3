#pragma once
// The robot table tennis task of Sec. III-B in Bullet (frame: table_tennis_options.hpp).
//
// The nominal serve is returned by a 9-DoF robot whose joints follow DMPs with a goal velocity
// (Kober et al. 2010), one per joint, fitted by imitation to the hand-coded player's stroke
// (hand_coded_player.hpp). theta (18 numbers) = the 9 goal positions [m, rad] followed by the 9
// goal velocities [m/s, rad/s]; the forcing weights stay those of the imitation. The initial
// policy is centred on the imitated goals with independent std initial_goal_std and
// initial_goal_velocity_std (defaults 0.01 and 0.1: nearly all initial samples hit the ball).
//
// The arm rests in its backswing posture until the stroke starts (hit time - movement_duration),
// runs the DMPs through the hit and follow_through seconds after it, and then stops. Reward and
// outcomes: landing.hpp. The episode ends once the outcome is known (the returned ball entered
// the table plane or hit the floor; 0.3 s after the planned hit without a touch) or at
// max_duration; with a noise-free launcher the ball's flight up to the stroke's start is
// simulated once and shared.
#include <nlohmann/json.hpp>

#include "engine/dmp/dmp.hpp"
#include "engine/tasks/table_tennis/hand_coded_player.hpp"
#include "engine/tasks/table_tennis/landing.hpp"
#include "engine/tasks/table_tennis/robot_arm.hpp"
#include "engine/tasks/table_tennis/table_tennis_options.hpp"
#include "engine/tasks/table_tennis/table_tennis_trace.hpp"
#include "engine/tasks/task.hpp"

namespace es {

class TableTennisTask final : public Task {
 public:
  explicit TableTennisTask(TableTennisOptions options);

  std::string name() const override { return "table-tennis"; }
  int parameter_dim() const override { return 2 * kRobotJoints; }
  std::vector<std::string> parameter_names() const override;
  Gaussian initial_policy() const override;
  const std::vector<OutcomeSpace>& outcome_spaces() const override { return spaces_; }
  Rollout rollout(const Vec& theta, std::uint64_t seed, bool keep_trace) const override;
  nlohmann::json options() const override { return options_.to_json(); }
  double beta_unit() const override { return options_.beta_unit; }

  const TableTennisOptions& table_tennis_options() const { return options_; }
  const RobotArm& arm() const { return arm_; }
  const HittingPlan& plan() const { return plan_; }
  const Dmp& dmp() const { return dmp_; }
  const DmpParameters& imitation() const { return imitation_; }
  // The imitated goals and goal velocities: the initial policy's mean.
  Vec imitated_theta() const;
  // Joint trajectory of the stroke for theta, from its start, sampled every dt, as long as the
  // arm moves (movement_duration + follow_through).
  JointTrajectory stroke(const Vec& theta) const;
  // The same joint positions from the precomputed linear response the rollout uses.
  Mat stroke_positions(const Vec& theta) const;
  int stroke_start_step() const { return start_step_; }

 private:
  Rollout failed(const std::string& why) const;

  TableTennisOptions options_;
  RobotArm arm_;
  HittingPlan plan_;
  Dmp dmp_;
  DmpParameters imitation_;
  // The DMP is linear in its goal and goal velocity, so its joint positions are
  // base + d_goal * (g - g0) + d_goal_velocity * (gdot - gdot0), each column computed once
  // by Dmp::rollout; a rollout then costs three multiply-adds per joint and step.
  Mat base_, d_goal_, d_goal_velocity_;
  int start_step_ = 0;
  // Without launcher noise the ball flies the same way in every rollout until the arm starts
  // to move: that part is simulated once (in Bullet, racket at rest), and each rollout's fresh
  // world starts from the ball's state at the stroke's start. Empty with noise.
  bool cached_serve_ = false;
  BallState ball_at_start_;
  double min_distance_before_start_ = 1e9;
  TableTennisTrace trace_before_start_;
  std::vector<OutcomeSpace> spaces_;
};

}  // namespace es
