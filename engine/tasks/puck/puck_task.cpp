#include "engine/tasks/puck/puck_task.hpp"

#include <box2d/box2d.h>

#include <cmath>

#include "engine/core/json_options.hpp"
#include "engine/core/limits.hpp"
#include "engine/tasks/planar_arm.hpp"

namespace es {
namespace {
// Ranges of the options: coordinates and sizes in metres, angles in radians, costs in reward
// units per m^2 and per (rad/s^2)^2 s. Inside them Box2D gets a valid world (float coordinates,
// positive sizes) and the reward stays finite.
constexpr double kMaxCoordinate = 100.0;
constexpr double kMinSize = 1e-3, kMaxSize = 10.0;
constexpr double kMaxAngle = 100.0;
constexpr double kMaxCost = 1e9;
constexpr int kMaxSteps = 10000;
constexpr int kMaxSubsteps = 100;
// A rollout that went wrong gets this reward: finite, and below any the task can give
// (a puck 10 m from the goal costs 1e5 at the default distance cost).
constexpr double kPenalty = -1e9;
// Beyond this a pose is not one Box2D's floats can hold (the world would assert, not fail).
constexpr double kMaxPose = 1e6;

}  // namespace

PuckOptions PuckOptions::from_json(const nlohmann::json& j) {
  using namespace limits;
  OptionReader r(j, "puck task options");
  PuckOptions o;
  o.link_lengths = r.vector_in("link_lengths", o.link_lengths, kLinks, 0.01, kMaxSize);
  o.start = r.vector_in("start", Vec(Vec::Zero(0)), -1, -kMaxAngle, kMaxAngle);
  if (o.start.size() != 0 && o.start.size() != kLinks) {
    r.fail("start", "must have " + std::to_string(kLinks) + " entries (got " + std::to_string(o.start.size()) + ")");
  }
  o.steps = r.integer("steps", o.steps, 1, kMaxSteps);
  o.dt = r.in_range("dt", o.dt, 1e-4, 0.1);
  o.substeps = r.integer("substeps", o.substeps, 1, kMaxSubsteps);
  o.basis = r.integer("basis", o.basis, 1, kMaxDmpBasis);
  if (kLinks * (o.basis + 1) > kMaxParameterDim) {
    r.fail("basis", "makes " + std::to_string(kLinks) + " x (" + std::to_string(o.basis) +
                        " + 1) = " + std::to_string(kLinks * (o.basis + 1)) +
                        " policy parameters, more than the limit of " + std::to_string(kMaxParameterDim));
  }
  o.paddle_half_extents = r.vector_in("paddle_half_extents", o.paddle_half_extents, 2, kMinSize, kMaxSize);
  o.puck_radius = r.in_range("puck_radius", o.puck_radius, kMinSize, kMaxSize);
  o.puck_start = r.vector_in("puck_start", o.puck_start, 2, -kMaxCoordinate, kMaxCoordinate);
  o.linear_damping = r.in_range("linear_damping", o.linear_damping, 0.01, 100.0);
  o.restitution = r.in_range("restitution", o.restitution, 0.0, 1.0);
  o.stop_speed = r.in_range("stop_speed", o.stop_speed, 1e-6, 10.0);
  o.max_slide_time = r.in_range("max_slide_time", o.max_slide_time, 0.0, 600.0);
  o.table_lo = r.vector_in("table_lo", o.table_lo, 2, -kMaxCoordinate, kMaxCoordinate);
  o.table_hi = r.vector_in("table_hi", o.table_hi, 2, -kMaxCoordinate, kMaxCoordinate);
  if (!(o.table_hi.array() - o.table_lo.array() > 2 * o.puck_radius + kMinSize).all())
    r.fail("table_hi", "must exceed table_lo by more than the puck's diameter");
  o.goal_lo = r.vector_in("goal_lo", o.goal_lo, 2, -kMaxCoordinate, kMaxCoordinate);
  o.goal_hi = r.vector_in("goal_hi", o.goal_hi, 2, -kMaxCoordinate, kMaxCoordinate);
  if (!(o.goal_hi.array() - o.goal_lo.array() >= kMinSize).all())
    r.fail("goal_hi", "must exceed goal_lo by at least " + format_number(kMinSize) + " m");
  if (!((o.goal_lo.array() >= o.table_lo.array()).all() && (o.goal_hi.array() <= o.table_hi.array()).all()))
    r.fail("goal_lo", "and 'goal_hi' must lie on the table (inside table_lo, table_hi)");
  const Eigen::Vector2d margin = Eigen::Vector2d::Constant(o.puck_radius);
  if (!((o.puck_start - margin).array() > o.table_lo.array()).all() ||
      !((o.puck_start + margin).array() < o.table_hi.array()).all())
    r.fail("puck_start", "must put the whole puck on the table");
  o.distance_cost = r.in_range("distance_cost", o.distance_cost, 0, kMaxCost);
  o.action_cost = r.in_range("action_cost", o.action_cost, 0, kMaxCost);
  o.beta_unit = r.in_range("beta_unit", o.beta_unit, 1e-9, 1e3);
  o.initial_goal = r.vector_in("initial_goal", Vec::Zero(kLinks), kLinks, -kMaxAngle, kMaxAngle);
  o.initial_goal_std = r.in_range("initial_goal_std", o.initial_goal_std, 1e-6, 100.0);
  o.initial_weight_std = r.in_range("initial_weight_std", o.initial_weight_std, 1e-6, 1e4);
  r.finish();
  return o;
}

nlohmann::json PuckOptions::to_json() const {
  auto pair = [](const Eigen::Vector2d& v) { return nlohmann::json::array({v.x(), v.y()}); };
  Vec start_or_default = start;
  if (start_or_default.size() == 0) {
    start_or_default.resize(kLinks);
    start_or_default << 1.2, -2.4, 1.2;
  }
  return {{"link_lengths", es::to_json(link_lengths)},
          {"start", es::to_json(start_or_default)},
          {"steps", steps},
          {"dt", dt},
          {"substeps", substeps},
          {"basis", basis},
          {"paddle_half_extents", pair(paddle_half_extents)},
          {"puck_radius", puck_radius},
          {"puck_start", pair(puck_start)},
          {"linear_damping", linear_damping},
          {"restitution", restitution},
          {"stop_speed", stop_speed},
          {"max_slide_time", max_slide_time},
          {"table_lo", pair(table_lo)},
          {"table_hi", pair(table_hi)},
          {"goal_lo", pair(goal_lo)},
          {"goal_hi", pair(goal_hi)},
          {"distance_cost", distance_cost},
          {"action_cost", action_cost},
          {"beta_unit", beta_unit},
          {"initial_goal", es::to_json(initial_goal.size() ? initial_goal : Vec(Vec::Zero(kLinks)))},
          {"initial_goal_std", initial_goal_std},
          {"initial_weight_std", initial_weight_std}};
}

PuckTask::PuckTask(PuckOptions options)
    : options_(std::move(options)),
      dmp_(DmpConfig{.joints = PuckOptions::kLinks,
                     .basis = options_.basis,
                     .tau = options_.steps * options_.dt,
                     .duration = options_.steps * options_.dt,
                     .dt = options_.dt,
                     .substeps = 10,
                     .alpha_z = 25.0,
                     // Goal angles may equal the start's (e.g. a joint that keeps its bend), and
                     // Ijspeert's (g - y0) scaling would then switch that joint's weights off.
                     .scale = ForcingScale::kUnit,
                     .tabulate_steps = options_.steps}) {
  if (options_.initial_goal.size() == 0) options_.initial_goal = Vec::Zero(PuckOptions::kLinks);
  if (options_.start.size() == 0) {
    options_.start.resize(PuckOptions::kLinks);
    options_.start << 1.2, -2.4, 1.2;
  }

  OutcomeSpace pos;
  pos.name = "final-position";
  pos.description = "where the puck came to rest on the table";
  pos.unit = "m";
  pos.dim = 2;
  pos.lo = options_.table_lo;
  pos.hi = options_.table_hi;
  pos.region_lo = options_.goal_lo;
  pos.region_hi = options_.goal_hi;
  OutcomeSpace x;
  x.name = "final-x";
  x.description = "how far along the table (x) the puck came to rest";
  x.unit = "m";
  x.dim = 1;
  x.lo = Vec::Constant(1, options_.table_lo.x());
  x.hi = Vec::Constant(1, options_.table_hi.x());
  x.region_lo = Vec::Constant(1, options_.goal_lo.x());
  x.region_hi = Vec::Constant(1, options_.goal_hi.x());
  OutcomeSpace third;
  third.name = "goal-third";
  third.description = "which third of the goal (along y) the puck came to rest in, or missed (finite)";
  third.unit = "class";
  third.dim = 1;
  third.finite = true;
  third.labels = {"goal third y-low", "goal third y-middle", "goal third y-high", "missed"};
  spaces_ = {pos, x, third};
}

std::vector<std::string> PuckTask::parameter_names() const {
  return layout().names();
}

Gaussian PuckTask::initial_policy() const {
  return layout().initial_policy(options_.initial_goal, options_.initial_goal_std, options_.initial_weight_std);
}

JointTrajectory PuckTask::joint_trajectory(const Vec& theta) const {
  return dmp_.rollout(layout().parameters(theta), options_.start, options_.steps);
}

std::vector<Eigen::Vector2d> PuckTask::forward_kinematics(const Vec& q) const {
  return planar_chain(q, options_.link_lengths);
}

int PuckTask::goal_third(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d lo = options_.goal_lo, hi = options_.goal_hi;
  if (!p.allFinite() || !((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all())) return 3;
  const int third = static_cast<int>(3.0 * (p.y() - lo.y()) / (hi.y() - lo.y()));
  return std::min(third, 2);  // p.y() == hi.y() belongs to the upper third
}

double PuckTask::goal_distance(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d outside =
      (options_.goal_lo - p).cwiseMax(p - options_.goal_hi).cwiseMax(Eigen::Vector2d::Zero());
  return outside.norm();
}

Rollout PuckTask::rollout(const Vec& theta, std::uint64_t /*seed*/, bool keep_trace) const {
  const int T = options_.steps;
  const double dt = options_.dt;
  Rollout out;
  auto fail = [&](const std::string& why) {
    out.valid = false;
    out.warning = "puck: " + why;
    out.reward = kPenalty;
    out.outcomes = {Vec(options_.puck_start), Vec::Constant(1, options_.puck_start.x()), Vec::Constant(1, 3)};
    out.trace.reset();
    return out;
  };
  if (theta.size() != parameter_dim() || !theta.allFinite()) {
    return fail("parameters are not finite or have the wrong size");
  }
  const JointTrajectory traj = joint_trajectory(theta);
  if (!traj.position.allFinite() || !traj.acceleration.allFinite() || traj.position.cwiseAbs().maxCoeff() > kMaxPose) {
    return fail("the movement primitive's joint angles are beyond what the simulation can hold");
  }

  // Paddle pose (centre = end of the last link, absolute angle) at every step of the movement.
  const int S = static_cast<int>(traj.position.rows());
  std::vector<std::vector<Eigen::Vector2d>> joints(S);
  std::vector<double> paddle_angle(S);
  for (int k = 0; k < S; ++k) {
    joints[k] = forward_kinematics(traj.position.row(k).transpose());
    paddle_angle[k] = traj.position.row(k).sum();
  }
  auto paddle_pose = [&](int k, b2Vec2& centre, float& angle) {
    const Eigen::Vector2d& c = joints[std::min(k, S - 1)].back();
    centre.Set(static_cast<float>(c.x()), static_cast<float>(c.y()));
    angle = static_cast<float>(paddle_angle[std::min(k, S - 1)]);
  };

  b2World world(b2Vec2(0.0f, 0.0f));
  // Walls: a closed chain along the table's edges (static, so the kinematic paddle passes them).
  {
    b2BodyDef def;
    b2Body* table = world.CreateBody(&def);
    const auto lo = options_.table_lo.cast<float>(), hi = options_.table_hi.cast<float>();
    const b2Vec2 corners[4] = {{lo.x(), lo.y()}, {lo.x(), hi.y()}, {hi.x(), hi.y()}, {hi.x(), lo.y()}};
    b2ChainShape chain;
    chain.CreateLoop(corners, 4);
    b2FixtureDef fd;
    fd.shape = &chain;
    fd.restitution = static_cast<float>(options_.restitution);
    fd.friction = 0.0f;
    table->CreateFixture(&fd);
  }
  // The paddle: the only part of the arm at the puck's height (the links pass above the table).
  b2Body* paddle = nullptr;
  {
    b2BodyDef def;
    def.type = b2_kinematicBody;
    paddle_pose(0, def.position, def.angle);
    paddle = world.CreateBody(&def);
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(options_.paddle_half_extents.x()),
                 static_cast<float>(options_.paddle_half_extents.y()));
    b2FixtureDef fd;
    fd.shape = &box;
    fd.restitution = static_cast<float>(options_.restitution);
    fd.friction = 0.2f;
    paddle->CreateFixture(&fd);
  }
  b2Body* puck = nullptr;
  {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position.Set(static_cast<float>(options_.puck_start.x()), static_cast<float>(options_.puck_start.y()));
    def.linearDamping = static_cast<float>(options_.linear_damping);
    def.angularDamping = static_cast<float>(options_.linear_damping);
    def.bullet = true;  // continuous collision against the fast paddle and the walls
    puck = world.CreateBody(&def);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(options_.puck_radius);
    b2FixtureDef fd;
    fd.shape = &circle;
    fd.density = 1.0f;
    fd.restitution = static_cast<float>(options_.restitution);
    fd.friction = 0.2f;
    puck->CreateFixture(&fd);
  }

  PuckTrace trace;
  auto record = [&](int k) {
    if (!keep_trace) return;
    trace.joints.push_back(joints[std::min(k, S - 1)]);
    trace.paddle_angle.push_back(paddle_angle[std::min(k, S - 1)]);
    const b2Vec2 p = puck->GetPosition();
    trace.puck.emplace_back(p.x, p.y);
  };
  record(0);

  const float h = static_cast<float>(dt / options_.substeps);
  int hit_step = -1;
  // The puck rests until struck, and only the paddle can set it moving: the first step it moves
  // is the hit (a contact can begin and end within one step, so the contact list would miss it).
  auto moving = [&] { return puck->GetLinearVelocity().LengthSquared() > 0.0f; };
  double action = 0.0;
  // The arm's movement: the paddle follows the DMP exactly (re-anchored on its pose every step,
  // moving at the velocity that reaches the next pose in one step, as the reacher's links).
  for (int k = 0; k < T; ++k) {
    b2Vec2 c0, c1;
    float a0, a1;
    paddle_pose(k, c0, a0);
    paddle_pose(k + 1, c1, a1);
    paddle->SetTransform(c0, a0);
    paddle->SetLinearVelocity(b2Vec2((c1.x - c0.x) / static_cast<float>(dt), (c1.y - c0.y) / static_cast<float>(dt)));
    paddle->SetAngularVelocity((a1 - a0) / static_cast<float>(dt));
    for (int s = 0; s < options_.substeps; ++s) world.Step(h, 8, 3);
    if (hit_step < 0 && moving()) hit_step = k + 1;
    action += traj.acceleration.row(k).squaredNorm() * dt;
    record(k + 1);
  }
  // The slide: the arm rests at its last pose until the puck stops or the time is up.
  {
    b2Vec2 c;
    float a;
    paddle_pose(T, c, a);
    paddle->SetTransform(c, a);
    paddle->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    paddle->SetAngularVelocity(0.0f);
  }
  const int slide_steps = static_cast<int>(std::ceil(options_.max_slide_time / dt));
  for (int k = 0; k < slide_steps && puck->GetLinearVelocity().Length() >= options_.stop_speed; ++k) {
    for (int s = 0; s < options_.substeps; ++s) world.Step(h, 8, 3);
    if (hit_step < 0 && moving()) hit_step = T + k + 1;
    record(T + k + 1);
  }

  const b2Vec2 pf = puck->GetPosition();
  const Eigen::Vector2d p(pf.x, pf.y);
  // The walls hold the puck; one found beyond them (a tunnelling through a wall) or non-finite
  // is a simulation failure, not an outcome.
  const Eigen::Vector2d margin = Eigen::Vector2d::Constant(1e-3);
  if (!p.allFinite() || !((p.array() >= (options_.table_lo - margin).array()).all() &&
                          (p.array() <= (options_.table_hi + margin).array()).all())) {
    return fail("the puck left the table");
  }
  const double d = goal_distance(p);
  out.reward = -options_.distance_cost * d * d - options_.action_cost * action;
  if (!std::isfinite(out.reward)) return fail("the reward is not finite");
  out.outcomes = {Vec(p), Vec::Constant(1, p.x()), Vec::Constant(1, goal_third(p))};

  if (keep_trace) {
    trace.dt = dt;
    trace.arm_steps = T;
    trace.paddle_half_extents = options_.paddle_half_extents;
    trace.puck_radius = options_.puck_radius;
    trace.hit_step = hit_step;
    trace.table_lo = options_.table_lo;
    trace.table_hi = options_.table_hi;
    trace.goal_lo = options_.goal_lo;
    trace.goal_hi = options_.goal_hi;
    out.trace = std::move(trace);
  }
  return out;
}

}  // namespace es
