#include "engine/tasks/reacher/reacher_task.hpp"

#include <cmath>
#include <memory>
#include <numbers>

#include "engine/core/json_options.hpp"
#include "engine/core/limits.hpp"
#include "engine/tasks/planar_arm.hpp"
#include "engine/tasks/reacher/link_sweep.hpp"

namespace es {
namespace {
// Ranges of the reacher's options (README, "Limits"): coordinates and sizes in metres, angles in
// radians, costs in reward units per m^2, per (rad/s^2)^2 s and per contact step.
constexpr double kMaxCoordinate = 1000.0;
constexpr double kMinSize = 1e-3, kMaxSize = 100.0;
constexpr double kMaxAngle = 1000.0;
constexpr double kMaxCost = 1e9;
constexpr double kMinExtent = 1e-3;
// Beyond this, a pose is not one Box2D's floats can hold (the world would assert, not fail).
constexpr double kMaxPose = 1e6;
}  // namespace

ReacherObstacle obstacle_from_json(const nlohmann::json& j, const std::string& context) {
  OptionReader r(j, context);
  ReacherObstacle o;
  const std::string shape = r.string("shape", "circle");
  const Vec c = r.vector_in("center", Vec::Zero(2), 2, -kMaxCoordinate, kMaxCoordinate);
  o.center = c;
  if (shape == "circle") {
    o.shape = ReacherObstacle::Shape::kCircle;
    o.radius = r.in_range("radius", 0.2, kMinSize, kMaxSize);
  } else if (shape == "box") {
    o.shape = ReacherObstacle::Shape::kBox;
    const Vec h = r.vector_in("half_extents", Vec::Constant(2, 0.2), 2, kMinSize, kMaxSize);
    o.half_extents = h;
    o.angle = r.in_range("angle", 0.0, -kMaxAngle, kMaxAngle);
  } else {
    r.fail("shape", "must be \"circle\" or \"box\" (got \"" + shape + "\")");
  }
  r.finish();
  return o;
}

nlohmann::json obstacle_to_json(const ReacherObstacle& o) {
  if (o.shape == ReacherObstacle::Shape::kCircle) {
    return {{"shape", "circle"}, {"center", {o.center.x(), o.center.y()}}, {"radius", o.radius}};
  }
  return {{"shape", "box"},
          {"center", {o.center.x(), o.center.y()}},
          {"half_extents", {o.half_extents.x(), o.half_extents.y()}},
          {"angle", o.angle}};
}

// Every option has a range in which Box2D gets a valid world (float coordinates, positive sizes)
// and the reward stays finite: link_length 1e308 or dt 1e-320 are rejected here instead of
// aborting on an assertion inside Box2D.
ReacherOptions ReacherOptions::from_json(const nlohmann::json& j) {
  using namespace limits;
  OptionReader r(j, "reacher task options");
  ReacherOptions o;
  o.links = r.integer("links", o.links, 3, kMaxReacherLinks);
  o.link_length = r.in_range("link_length", o.link_length, 0.01, 100.0);
  o.steps = r.integer("steps", o.steps, 1, kMaxReacherSteps);
  o.dt = r.in_range("dt", o.dt, 1e-4, 0.1);
  o.basis = r.integer("basis", o.basis, 1, kMaxReacherBasis);
  if (o.links * (o.basis + 1) > kMaxParameterDim) {
    r.fail("basis", "and 'links' make " + std::to_string(o.links) + " x (" + std::to_string(o.basis) +
                        " + 1) = " + std::to_string(o.links * (o.basis + 1)) +
                        " policy parameters, more than the limit of " + std::to_string(kMaxParameterDim));
  }
  o.target = r.vector_in("target", o.target, 2, -kMaxCoordinate, kMaxCoordinate);
  o.distance_cost = r.in_range("distance_cost", o.distance_cost, 0, kMaxCost);
  o.action_cost = r.in_range("action_cost", o.action_cost, 0, kMaxCost);
  o.obstacle_penalty = r.in_range("obstacle_penalty", o.obstacle_penalty, 0, kMaxCost);
  o.beta_unit = r.in_range("beta_unit", o.beta_unit, 1e-9, 1e3);
  if (const auto* obs = r.raw("obstacles")) {
    if (!obs->is_array()) r.fail("obstacles", "must be an array");
    if (obs->size() > static_cast<std::size_t>(kMaxReacherObstacles)) {
      r.fail("obstacles", "holds " + std::to_string(obs->size()) + " obstacles, more than the limit of " +
                              std::to_string(kMaxReacherObstacles));
    }
    for (std::size_t i = 0; i < obs->size(); ++i) {
      o.obstacles.push_back(obstacle_from_json((*obs)[i], r.context() + ": obstacles[" + std::to_string(i) + "]"));
    }
  }
  o.outcome_joint = r.integer("outcome_joint", o.outcome_joint, 1, kMaxReacherLinks);
  if (o.outcome_joint > o.links) r.fail("outcome_joint", "must not exceed the number of links");
  o.middle_joint_lo = r.vector_in("middle_joint_lo", o.middle_joint_lo, 2, -kMaxCoordinate, kMaxCoordinate);
  o.middle_joint_hi = r.vector_in("middle_joint_hi", o.middle_joint_hi, 2, -kMaxCoordinate, kMaxCoordinate);
  o.end_effector_lo = r.vector_in("end_effector_lo", o.end_effector_lo, 2, -kMaxCoordinate, kMaxCoordinate);
  o.end_effector_hi = r.vector_in("end_effector_hi", o.end_effector_hi, 2, -kMaxCoordinate, kMaxCoordinate);
  // A domain box narrower than this has grid cells below the features' bandwidths' floor.
  if (!(o.middle_joint_hi.array() - o.middle_joint_lo.array() >= kMinExtent).all())
    r.fail("middle_joint_hi", "must exceed middle_joint_lo by at least " + format_number(kMinExtent) + " m");
  if (!(o.end_effector_hi.array() - o.end_effector_lo.array() >= kMinExtent).all())
    r.fail("end_effector_hi", "must exceed end_effector_lo by at least " + format_number(kMinExtent) + " m");
  o.zone_cells = r.integer("zone_cells", o.zone_cells, 1, kMaxZoneCells);
  o.initial_goal = r.vector_in("initial_goal", Vec::Zero(o.links), o.links, -kMaxAngle, kMaxAngle);
  o.initial_goal_std = r.in_range("initial_goal_std", o.initial_goal_std, 1e-6, 100.0);
  o.initial_weight_std = r.in_range("initial_weight_std", o.initial_weight_std, 1e-6, 1e4);
  r.finish();
  return o;
}

nlohmann::json ReacherOptions::to_json() const {
  nlohmann::json obs = nlohmann::json::array();
  for (const auto& o : obstacles) obs.push_back(obstacle_to_json(o));
  return {{"links", links},
          {"link_length", link_length},
          {"steps", steps},
          {"dt", dt},
          {"basis", basis},
          {"target", {target.x(), target.y()}},
          {"distance_cost", distance_cost},
          {"action_cost", action_cost},
          {"obstacle_penalty", obstacle_penalty},
          {"beta_unit", beta_unit},
          {"obstacles", obs},
          {"outcome_joint", outcome_joint},
          {"middle_joint_lo", {middle_joint_lo.x(), middle_joint_lo.y()}},
          {"middle_joint_hi", {middle_joint_hi.x(), middle_joint_hi.y()}},
          {"end_effector_lo", {end_effector_lo.x(), end_effector_lo.y()}},
          {"end_effector_hi", {end_effector_hi.x(), end_effector_hi.y()}},
          {"zone_cells", zone_cells},
          {"initial_goal", es::to_json(initial_goal.size() ? initial_goal : Vec(Vec::Zero(links)))},
          {"initial_goal_std", initial_goal_std},
          {"initial_weight_std", initial_weight_std}};
}

ReacherTask::ReacherTask(ReacherOptions options)
    : options_(std::move(options)),
      dmp_(DmpConfig{.joints = options_.links,
                     .basis = options_.basis,
                     .tau = options_.steps * options_.dt,
                     .duration = options_.steps * options_.dt,
                     .dt = options_.dt,
                     .substeps = 10,
                     .alpha_z = 25.0,
                     // The start is stretched straight up, so most goals equal their start
                     // angle and Ijspeert's (g - y0) scaling would switch the weights off.
                     .scale = ForcingScale::kUnit,
                     .tabulate_steps = options_.steps}) {
  if (options_.initial_goal.size() == 0) options_.initial_goal = Vec::Zero(options_.links);
  start_ = Vec::Zero(options_.links);
  link_lengths_ = Vec::Constant(options_.links, options_.link_length);
  start_[0] = std::numbers::pi / 2;

  OutcomeSpace mj;
  mj.name = "middle-joint";
  mj.description = "position of the end of link " + std::to_string(options_.outcome_joint) +
                   " at the last step (the paper's outcome)";
  mj.unit = "m";
  mj.dim = 2;
  mj.lo = options_.middle_joint_lo;
  mj.hi = options_.middle_joint_hi;
  OutcomeSpace ee = mj;
  ee.name = "end-effector";
  ee.description = "position of the end effector at the last step";
  ee.lo = options_.end_effector_lo;
  ee.hi = options_.end_effector_hi;
  // Regions of interest (skill selection's "region" targets): a 1 m square around the target for
  // the end effector, and for the middle joint the same square around the point where the middle
  // joint sits when the stretched arm points at the target (outcome_joint / links of the way).
  const Eigen::Vector2d half(0.5, 0.5);
  const Eigen::Vector2d middle_at_target =
      options_.target * (static_cast<double>(options_.outcome_joint) / static_cast<double>(options_.links));
  mj.region_lo = (middle_at_target - half).cwiseMax(mj.lo);
  mj.region_hi = (middle_at_target + half).cwiseMin(mj.hi);
  ee.region_lo = (options_.target - half).cwiseMax(ee.lo);
  ee.region_hi = (options_.target + half).cwiseMin(ee.hi);
  OutcomeSpace zone;
  zone.name = "middle-joint-zone";
  zone.description = "cell of a " + std::to_string(options_.zone_cells) + "x" + std::to_string(options_.zone_cells) +
                     " grid over the middle-joint domain in which the middle joint ends (finite)";
  zone.unit = "class";
  zone.dim = 1;
  zone.finite = true;
  for (int r = 0; r < options_.zone_cells; ++r) {
    for (int c = 0; c < options_.zone_cells; ++c) {
      zone.labels.push_back("zone x" + std::to_string(c) + " y" + std::to_string(r));
    }
  }
  zone.labels.push_back("outside");
  spaces_ = {mj, ee, zone};
}

std::vector<std::string> ReacherTask::parameter_names() const {
  return layout().names();
}

Gaussian ReacherTask::initial_policy() const {
  return layout().initial_policy(options_.initial_goal, options_.initial_goal_std, options_.initial_weight_std);
}

JointTrajectory ReacherTask::joint_trajectory(const Vec& theta) const {
  return dmp_.rollout(layout().parameters(theta), start_, options_.steps);
}

std::vector<Eigen::Vector2d> ReacherTask::forward_kinematics(const Vec& q) const {
  return planar_chain(q, link_lengths_);
}

Rollout ReacherTask::rollout(const Vec& theta, std::uint64_t /*seed*/, bool keep_trace) const {
  const int T = options_.steps;
  const double dt = options_.dt, L = options_.link_length;
  Rollout out;
  if (theta.size() != parameter_dim() || !theta.allFinite()) {
    out.valid = false;
    out.warning = "reacher: parameters are not finite or have the wrong size";
    out.reward = -1e9;
    out.outcomes = {Vec::Zero(2), Vec::Zero(2), Vec::Constant(1, spaces_[2].classes() - 1)};
    return out;
  }
  const JointTrajectory traj = joint_trajectory(theta);
  // Parameters far out in the tails give joint angles no float holds (or NaN): Box2D's float
  // transforms and boxes would be meaningless (its checks assert), so such a rollout fails here,
  // with the penalty reward.
  if (!traj.position.allFinite() || !traj.acceleration.allFinite() || traj.position.cwiseAbs().maxCoeff() > kMaxPose) {
    out.valid = false;
    out.warning = "reacher: the movement primitive's joint angles are beyond what the simulation can hold";
    out.reward = -1e9;
    out.outcomes = {Vec::Zero(2), Vec::Zero(2), Vec::Constant(1, spaces_[2].classes() - 1)};
    return out;
  }

  // Without obstacles to touch and without a trace, only the last step decides where the links
  // end (sweep_links re-anchors them on their exact pose each step), so only its two poses are
  // computed: the same numbers, without the sines and cosines of the other 99.
  const bool every_pose = keep_trace || !options_.obstacles.empty();
  ReacherTrace trace;
  const LinkSweep sweep = sweep_links(link_poses(every_pose ? traj.position : Mat(traj.position.bottomRows(2)), L), L,
                                      dt, options_.obstacles, keep_trace ? &trace : nullptr);
  const int contact_steps = sweep.contact_steps;
  double action = 0.0;
  for (int k = 0; k < T; ++k) action += traj.acceleration.row(k).squaredNorm() * dt;

  const std::vector<Eigen::Vector2d>& final_pts = sweep.final_points;
  const Eigen::Vector2d ee = final_pts.back();
  const Eigen::Vector2d mj = final_pts[options_.outcome_joint];
  const double d2 = (ee - options_.target).squaredNorm();
  out.reward = -options_.distance_cost * d2 - options_.action_cost * action - options_.obstacle_penalty * contact_steps;
  if (!std::isfinite(out.reward) || !ee.allFinite() || !mj.allFinite()) {
    out.valid = false;
    out.warning = "reacher: simulation produced a non-finite state";
    out.reward = -1e9;
  }

  const OutcomeSpace& zone = spaces_[2];
  int cls = zone.classes() - 1;  // "outside"
  const Eigen::Vector2d rel =
      (mj - options_.middle_joint_lo).cwiseQuotient(options_.middle_joint_hi - options_.middle_joint_lo);
  if ((rel.array() >= 0).all() && (rel.array() < 1).all()) {
    const int n = options_.zone_cells;
    cls = static_cast<int>(rel.y() * n) * n + static_cast<int>(rel.x() * n);
  }
  out.outcomes = {Vec(mj), Vec(ee), Vec::Constant(1, cls)};

  if (keep_trace) {
    trace.dt = dt;
    trace.target = options_.target;
    trace.obstacles = options_.obstacles;
    trace.outcome_joint = options_.outcome_joint;
    out.trace = std::move(trace);
  }
  return out;
}

}  // namespace es
