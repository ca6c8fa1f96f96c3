#include "engine/tasks/table_tennis/table_tennis_task.hpp"

#include <algorithm>
#include <cmath>

#include "engine/tasks/table_tennis/launcher.hpp"
#include "engine/tasks/table_tennis/stroke_simulation.hpp"

namespace es {
namespace {

const char* const kJointNames[kRobotJoints] = {
    "base_x", "base_y", "base_z", "shoulder_yaw", "shoulder_pitch", "shoulder_roll", "elbow", "forearm_roll", "wrist"};
// Without a touch by then the stroke has missed: the ball is past the racket.
constexpr double kMissGrace = 0.3;

DmpConfig dmp_config(const TableTennisOptions& o) {
  return DmpConfig{.joints = kRobotJoints,
                   .basis = o.dmp_basis,
                   .tau = o.movement_duration,
                   .duration = o.movement_duration,
                   .dt = o.dt,
                   .substeps = 2,
                   .alpha_z = 25.0,
                   // The floating base starts and ends near the same offset: Ijspeert's
                   // (g - y0) scaling would switch its forcing term off.
                   .scale = ForcingScale::kUnit};
}

}  // namespace

TableTennisTask::TableTennisTask(TableTennisOptions options)
    : options_(std::move(options)),
      plan_(plan_stroke(options_, arm_, nominal_serve(options_))),
      dmp_(dmp_config(options_)) {
  imitation_ = dmp_.imitate(plan_.demo, true);
  const int steps = static_cast<int>(std::lround((options_.movement_duration + options_.follow_through) / options_.dt));
  start_step_ = static_cast<int>(std::lround(plan_.start_time / options_.dt));
  base_ = dmp_.rollout(imitation_, plan_.q_rest, steps).position;
  DmpParameters p = imitation_;
  p.goal.array() += 1.0;
  d_goal_ = dmp_.rollout(p, plan_.q_rest, steps).position - base_;
  p = imitation_;
  p.goal_velocity.array() += 1.0;
  d_goal_velocity_ = dmp_.rollout(p, plan_.q_rest, steps).position - base_;

  if (options_.launch_position_noise == 0.0 && options_.launch_velocity_noise == 0.0) {
    const Vec q_rest = base_.row(0).transpose();
    const StrokeResult before = simulate_stroke(
        options_, arm_, nominal_serve(options_), 0, [&](int, Vec& q) { q = q_rest; }, plan_.start_time,
        &trace_before_start_);
    cached_serve_ = before.valid && !before.info.hit && before.steps == start_step_;
    ball_at_start_ = before.ball;
    min_distance_before_start_ = before.info.min_racket_distance;
  }

  const double m = options_.landing_margin;
  OutcomeSpace position;
  position.name = "landing-position";
  position.description = "(x, y) where the returned ball first enters the table plane (the paper's outcome)";
  position.unit = "m";
  position.dim = 2;
  position.lo = Eigen::Vector2d(-options_.half_length() - m, -options_.half_width() - m);
  position.hi = Eigen::Vector2d(m, options_.half_width() + m);
  // The opponent's half of the table: where a return should land.
  position.region_lo = Eigen::Vector2d(-options_.half_length(), -options_.half_width());
  position.region_hi = Eigen::Vector2d(0.0, options_.half_width());
  OutcomeSpace speed;
  speed.name = "landing-speed";
  speed.description = "speed of the returned ball where it enters the table plane (Fig. 8)";
  speed.unit = "m/s";
  speed.dim = 1;
  speed.lo = Vec::Zero(1);
  speed.hi = Vec::Constant(1, options_.landing_speed_max);
  OutcomeSpace zone;
  zone.name = "landing-zone";
  zone.description = "cell of a 3x3 grid over the opponent's half where the return lands, or net, or out (finite)";
  zone.unit = "class";
  zone.dim = 1;
  zone.finite = true;
  const char* depth[3] = {"deep", "mid", "short"};
  // Seen from the robot, which looks along -x, +y is on its right.
  const char* side[3] = {"left", "centre", "right"};
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) zone.labels.push_back(std::string(depth[col]) + " " + side[row]);
  }
  zone.labels.push_back("net");
  zone.labels.push_back("out");
  spaces_ = {position, speed, zone};
}

std::vector<std::string> TableTennisTask::parameter_names() const {
  std::vector<std::string> names;
  for (const char* j : kJointNames) names.push_back(std::string(j) + ".goal");
  for (const char* j : kJointNames) names.push_back(std::string(j) + ".goal_velocity");
  return names;
}

Vec TableTennisTask::imitated_theta() const {
  Vec theta(parameter_dim());
  theta << imitation_.goal, imitation_.goal_velocity;
  return theta;
}

Gaussian TableTennisTask::initial_policy() const {
  Vec var(parameter_dim());
  var.head(kRobotJoints).setConstant(options_.initial_goal_std * options_.initial_goal_std);
  var.tail(kRobotJoints).setConstant(options_.initial_goal_velocity_std * options_.initial_goal_velocity_std);
  return Gaussian(imitated_theta(), var.asDiagonal());
}

JointTrajectory TableTennisTask::stroke(const Vec& theta) const {
  DmpParameters p = imitation_;
  p.goal = theta.head(kRobotJoints);
  p.goal_velocity = theta.tail(kRobotJoints);
  return dmp_.rollout(p, plan_.q_rest, static_cast<int>(base_.rows()) - 1);
}

Rollout TableTennisTask::failed(const std::string& why) const {
  Rollout out;
  out.valid = false;
  out.warning = "table-tennis: " + why;
  out.reward = options_.invalid_penalty;
  // Finite placeholders: the learner must never see a NaN.
  out.outcomes = {Vec(spaces_[0].lo), Vec::Zero(1), Vec::Constant(1, kZoneOut)};
  return out;
}

Mat TableTennisTask::stroke_positions(const Vec& theta) const {
  const Vec dg = theta.head(kRobotJoints) - imitation_.goal;
  const Vec dgd = theta.tail(kRobotJoints) - imitation_.goal_velocity;
  return base_ + d_goal_ * dg.asDiagonal() + d_goal_velocity_ * dgd.asDiagonal();
}

Rollout TableTennisTask::rollout(const Vec& theta, std::uint64_t seed, bool keep_trace) const {
  if (theta.size() != parameter_dim() || !theta.allFinite())
    return failed("parameters are not finite or have the wrong size");
  const TableTennisOptions& o = options_;
  const Vec dg = theta.head(kRobotJoints) - imitation_.goal;
  const Vec dgd = theta.tail(kRobotJoints) - imitation_.goal_velocity;
  const auto last = base_.rows() - 1;
  // Rest posture before the stroke, the DMP during it, standing still after it.
  auto joints_at = [&](int step, Vec& q) {
    const Eigen::Index k = std::clamp<Eigen::Index>(step - start_step_, 0, last);
    q = base_.row(k).transpose() + d_goal_.row(k).transpose().cwiseProduct(dg) +
        d_goal_velocity_.row(k).transpose().cwiseProduct(dgd);
  };

  TableTennisTrace trace;
  if (cached_serve_ && keep_trace) trace = trace_before_start_;
  StrokeResult res = cached_serve_ ? simulate_stroke(o, arm_, ball_at_start_, start_step_, joints_at,
                                                     plan_.hit_time + kMissGrace, keep_trace ? &trace : nullptr)
                                   : simulate_stroke(o, arm_, serve(o, seed), 0, joints_at, plan_.hit_time + kMissGrace,
                                                     keep_trace ? &trace : nullptr);
  if (!res.valid) return failed(res.warning);
  if (cached_serve_) res.info.min_racket_distance = std::min(res.info.min_racket_distance, min_distance_before_start_);
  const LandingInfo& info = res.info;
  Rollout out;
  out.reward = landing_reward(o, info);
  const Eigen::Vector3d where = info.landed ? info.landing_point : info.last_ball;
  out.outcomes = {Vec(where.head<2>()), Vec::Constant(1, info.landed ? info.landing_velocity.norm() : 0.0),
                  Vec::Constant(1, landing_zone(o, info))};
  if (!std::isfinite(out.reward) || !out.outcomes[0].allFinite() || !out.outcomes[1].allFinite()) {
    return failed("the reward or an outcome is not finite");
  }
  if (keep_trace) out.trace = std::move(trace);
  return out;
}

}  // namespace es
