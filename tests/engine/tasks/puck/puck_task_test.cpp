#include "engine/tasks/puck/puck_task.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/core/error.hpp"
#include "engine/core/json_options.hpp"
#include "engine/core/rng.hpp"
#include "engine/tasks/task_registry.hpp"

namespace es {
namespace {

// theta with zero forcing weights and the goal angles s * start: s = 1 keeps the arm still (the
// paddle never reaches the puck), s = 0 stretches it along +x through the puck at full speed.
Vec scaled_start(const PuckTask& task, double s) {
  const int B = task.puck_options().basis;
  const Vec start = vec_from_json(task.options()["start"]);
  Vec theta = Vec::Zero(task.parameter_dim());
  for (int j = 0; j < PuckOptions::kLinks; ++j) theta[j * (B + 1) + B] = s * start[j];
  return theta;
}

// The rollout's trace, which every valid rollout asked for one has.
const PuckTrace& trace_of(const Rollout& r) {
  const PuckTrace* t = trace_as<PuckTrace>(r);
  if (!t) throw std::logic_error("rollout without a puck trace");
  return *t;
}

std::string input_error(const nlohmann::json& options) {
  try {
    PuckOptions::from_json(options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Puck, IsRegisteredWithItsOutcomeSpaces) {
  const TaskEntry& e = find_task("puck");
  EXPECT_EQ(e.default_outcome(), "final-position");
  const auto task = make_task("puck", nlohmann::json::object());
  EXPECT_EQ(task->name(), "puck");
  EXPECT_EQ(task->parameter_dim(), 3 * 6);
  EXPECT_EQ(task->outcome_index("final-position"), 0);
  EXPECT_EQ(task->outcome_index("final-x"), 1);
  EXPECT_EQ(task->outcome_index("goal-third"), 2);
  const auto& spaces = task->outcome_spaces();
  EXPECT_FALSE(spaces[0].finite);
  EXPECT_EQ(spaces[0].dim, 2);
  EXPECT_EQ(spaces[1].dim, 1);
  EXPECT_TRUE(spaces[2].finite);
  EXPECT_EQ(spaces[2].classes(), 4);
  // The bounded domain of the final position is the table; its region of interest the goal.
  const PuckOptions o;
  EXPECT_EQ(Eigen::Vector2d(spaces[0].lo), o.table_lo);
  EXPECT_EQ(Eigen::Vector2d(spaces[0].hi), o.table_hi);
  EXPECT_EQ(Eigen::Vector2d(spaces[0].region_lo), o.goal_lo);
  EXPECT_EQ(spaces[1].hi[0], o.table_hi.x());
}

TEST(Puck, OptionsRoundTripWithEveryDefaultFilledIn) {
  const PuckTask task{PuckOptions{}};
  const nlohmann::json o = task.options();
  for (const char* key : {"link_lengths",
                          "start",
                          "steps",
                          "dt",
                          "substeps",
                          "basis",
                          "paddle_half_extents",
                          "puck_radius",
                          "puck_start",
                          "linear_damping",
                          "restitution",
                          "stop_speed",
                          "max_slide_time",
                          "table_lo",
                          "table_hi",
                          "goal_lo",
                          "goal_hi",
                          "distance_cost",
                          "action_cost",
                          "beta_unit",
                          "initial_goal",
                          "initial_goal_std",
                          "initial_weight_std"}) {
    EXPECT_TRUE(o.contains(key)) << key;
  }
  EXPECT_EQ(PuckTask(PuckOptions::from_json(o)).options(), o);
  EXPECT_DOUBLE_EQ(task.beta_unit(), 1e-2);
}

TEST(Puck, SameThetaAndSeedGiveTheSameRollout) {
  const PuckTask task{PuckOptions{}};
  Rng rng(3);
  const Mat theta = task.initial_policy().sample(rng, 5);
  for (Eigen::Index i = 0; i < theta.rows(); ++i) {
    const Vec t = theta.row(i).transpose();
    const Rollout a = task.rollout(t, 7, true), b = task.rollout(t, 7, true);
    const Rollout c = task.rollout(t, 8, false);  // no task noise: the seed changes nothing either
    EXPECT_EQ(a.reward, b.reward);
    EXPECT_EQ(a.reward, c.reward);
    for (std::size_t s = 0; s < a.outcomes.size(); ++s) EXPECT_EQ(a.outcomes[s], b.outcomes[s]);
    const auto& ta = trace_of(a);
    const auto& tb = trace_of(b);
    EXPECT_EQ(ta.puck, tb.puck);
    EXPECT_EQ(ta.hit_step, tb.hit_step);
  }
}

TEST(Puck, AStrikeIntoTheGoalBeatsAMissAndAnOvershoot) {
  const PuckTask task{PuckOptions{}};
  const Rollout into = task.rollout(scaled_start(task, 0.35), 0, true);
  const Rollout still = task.rollout(scaled_start(task, 1.0), 0, true);  // never touches the puck
  const Rollout hard = task.rollout(scaled_start(task, 0.0), 0, true);   // slides past the goal
  ASSERT_TRUE(into.valid && still.valid && hard.valid);

  EXPECT_EQ(into.outcomes[2][0], 1);  // the goal's middle third (the strike is along y = 0)
  EXPECT_EQ(task.goal_distance(into.outcomes[0]), 0.0);
  EXPECT_GE(trace_of(into).hit_step, 1);

  EXPECT_EQ(trace_of(still).hit_step, -1);
  EXPECT_EQ(still.outcomes[0], Vec(task.puck_options().puck_start));
  EXPECT_EQ(still.outcomes[2][0], 3);  // missed
  EXPECT_GT(hard.outcomes[0][0], task.puck_options().goal_hi.x());
  EXPECT_EQ(hard.outcomes[2][0], 3);

  EXPECT_GT(into.reward, still.reward + 500);
  EXPECT_GT(into.reward, hard.reward + 100);
  // Inside the goal only the effort costs: R = -action_cost * sum |qdd|^2 dt.
  const JointTrajectory traj = task.joint_trajectory(scaled_start(task, 0.35));
  double action = 0;
  for (int k = 0; k < traj.steps(); ++k) action += traj.acceleration.row(k).squaredNorm() * traj.dt;
  EXPECT_NEAR(into.reward, -task.puck_options().action_cost * action, 1e-9 * action);
  // The arm that stays still costs nothing but the distance.
  const double d = task.goal_distance(still.outcomes[0]);
  EXPECT_NEAR(still.reward, -task.puck_options().distance_cost * d * d, 1e-6);
}

TEST(Puck, FrictionStopsThePuck) {
  const PuckTask task{PuckOptions{}};
  const PuckOptions& o = task.puck_options();
  for (double s : {0.0, 0.35, 0.5}) {
    const Rollout r = task.rollout(scaled_start(task, s), 0, true);
    const auto& t = trace_of(r);
    ASSERT_GE(t.puck.size(), 2u);
    ASSERT_EQ(t.puck.size(), t.joints.size());
    ASSERT_EQ(t.puck.size(), t.paddle_angle.size());
    // The slide ended on the stop speed, not on the time limit...
    const int slide = static_cast<int>(t.puck.size()) - 1 - t.arm_steps;
    EXPECT_GT(slide, 0) << s;
    EXPECT_LT(slide * t.dt, o.max_slide_time) << s;
    // ... and the puck's last step is that slow, after moving at metres per second.
    const double last = (t.puck.back() - t.puck[t.puck.size() - 2]).norm() / t.dt;
    double fastest = 0;
    for (std::size_t k = 1; k < t.puck.size(); ++k)
      fastest = std::max(fastest, (t.puck[k] - t.puck[k - 1]).norm() / t.dt);
    EXPECT_LT(last, 2 * o.stop_speed) << s;
    EXPECT_GT(fastest, 1.0) << s;
  }
  // Without damping to speak of, the same strike is still sliding when the time is up.
  PuckOptions slippery;
  slippery.linear_damping = 0.01;
  slippery.max_slide_time = 2.0;
  const PuckTask ice{slippery};
  const Rollout sliding = ice.rollout(scaled_start(ice, 0.35), 0, true);
  const auto& t = trace_of(sliding);
  EXPECT_EQ(static_cast<int>(t.puck.size()) - 1 - t.arm_steps, static_cast<int>(std::ceil(2.0 / t.dt)));
}

TEST(Puck, GoalThirdClassesOfConstructedPositions) {
  const PuckTask task{PuckOptions{}};  // goal x in [2.4, 3.0], y in [-0.75, 0.75]
  EXPECT_EQ(task.goal_third({2.7, -0.6}), 0);
  EXPECT_EQ(task.goal_third({2.7, -0.75}), 0);  // on the low edge
  EXPECT_EQ(task.goal_third({2.4, 0.0}), 1);
  EXPECT_EQ(task.goal_third({2.7, 0.24}), 1);
  EXPECT_EQ(task.goal_third({2.7, 0.26}), 2);
  EXPECT_EQ(task.goal_third({3.0, 0.75}), 2);  // the far corner belongs to the upper third
  EXPECT_EQ(task.goal_third({2.39, 0.0}), 3);
  EXPECT_EQ(task.goal_third({3.01, 0.0}), 3);
  EXPECT_EQ(task.goal_third({2.7, 0.76}), 3);
  EXPECT_EQ(task.goal_third({1.25, 0.0}), 3);
  EXPECT_EQ(task.goal_third({std::nan(""), 0.0}), 3);
  EXPECT_EQ(task.outcome_spaces()[2].labels[3], "missed");
  EXPECT_DOUBLE_EQ(task.goal_distance({2.0, 0.0}), 0.4);
  EXPECT_DOUBLE_EQ(task.goal_distance({3.3, 1.15}), 0.5);  // 0.3 beyond in x, 0.4 in y
}

TEST(Puck, BadOptionsAreRejectedNamingTheKey) {
  EXPECT_NE(input_error({{"linear_damping", -1}}).find("'linear_damping'"), std::string::npos);
  EXPECT_NE(input_error({{"frobnicate", 1}}).find("'frobnicate' is not a known option"), std::string::npos);
  EXPECT_NE(input_error({{"link_lengths", {0.5, 0.5}}}).find("'link_lengths'"), std::string::npos);
  EXPECT_NE(input_error({{"start", {1.0}}}).find("'start'"), std::string::npos);
  EXPECT_NE(input_error({{"goal_lo", {5.0, -0.5}}, {"goal_hi", {6.0, 0.5}}}).find("'goal_lo'"), std::string::npos);
  EXPECT_NE(input_error({{"table_hi", {-0.2, -1.2}}}).find("'table_hi'"), std::string::npos);
  EXPECT_NE(input_error({{"puck_start", {10.0, 0.0}}}).find("'puck_start'"), std::string::npos);
  EXPECT_NE(input_error({{"restitution", 1.5}}).find("'restitution'"), std::string::npos);
  EXPECT_NE(input_error({{"steps", 0}}).find("'steps'"), std::string::npos);
  EXPECT_NE(input_error({{"basis", 100}}).find("'basis'"), std::string::npos);  // 303 parameters
  EXPECT_NE(input_error({{"dt", "fast"}}).find("'dt'"), std::string::npos);
  EXPECT_NE(input_error(nlohmann::json::array()).find("must be a JSON object"), std::string::npos);
  EXPECT_THROW(make_task("puck", {{"beta_unit", 0}}), InputError);
  EXPECT_EQ(input_error(nlohmann::json::object()), "");
}

TEST(Puck, NonFiniteThetaGivesAFinitePenaltyAndValidFalse) {
  const PuckTask task{PuckOptions{}};
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(), 1e300}) {
    Vec theta = scaled_start(task, 0.35);
    theta[2] = bad;
    const Rollout r = task.rollout(theta, 0, true);
    EXPECT_FALSE(r.valid) << bad;
    EXPECT_TRUE(std::isfinite(r.reward)) << bad;
    EXPECT_LT(r.reward, -1e6) << bad;
    EXPECT_NE(r.warning.find("puck:"), std::string::npos) << bad;
    ASSERT_EQ(r.outcomes.size(), 3u);
    EXPECT_TRUE(r.outcomes[0].allFinite());
    EXPECT_EQ(r.outcomes[0].size(), 2);
    EXPECT_EQ(r.outcomes[2][0], 3);
    EXPECT_EQ(trace_as<PuckTrace>(r), nullptr);
  }
  const Rollout wrong_size = task.rollout(Vec::Zero(4), 0, false);
  EXPECT_FALSE(wrong_size.valid);
}

}  // namespace
}  // namespace es
