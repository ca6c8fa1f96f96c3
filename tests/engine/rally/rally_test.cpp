// The adversarial setting (engine/rally): the opponent's predictions and reach decisions against
// values computed by hand, a predictable robot reached every time, and rallies that do not depend
// on the number of threads.
#include "engine/rally/rally.hpp"

#include <gtest/gtest.h>

#include "engine/core/error.hpp"
#include "engine/core/thread_pool.hpp"
#include "engine/learning/experiment_config.hpp"
#include "engine/tasks/task_registry.hpp"

namespace es {
namespace {

OpponentOptions scripted(OpponentModel model, int memory) {
  OpponentOptions o;
  o.model = model;
  o.memory = memory;
  o.ready = {-1.0, 0.0};
  o.speed = 1.0;
  o.reaction_time = 0.1;
  o.reach = 0.25;
  o.neighbours = 1;
  return o;
}

TEST(Opponent, GaussianPredictsTheMeanOfTheLastMemoryLandings) {
  Opponent op(scripted(OpponentModel::kGaussian, 3));
  EXPECT_EQ(op.predict(), Eigen::Vector2d(-1.0, 0.0));  // nothing seen: its ready position
  for (const Eigen::Vector2d& l : {Eigen::Vector2d(-1.2, 0.6), Eigen::Vector2d(-0.4, 0.2), Eigen::Vector2d(-0.8, -0.4),
                                   Eigen::Vector2d(-0.6, 0.5), Eigen::Vector2d(-0.2, -0.1)}) {
    op.observe(l);
  }
  // The last three: (-0.8, -0.4), (-0.6, 0.5), (-0.2, -0.1).
  EXPECT_EQ(op.seen(), 3);
  EXPECT_NEAR(op.predict().x(), -0.5333333333333333, 1e-12);
  EXPECT_NEAR(op.predict().y(), 0.0, 1e-12);
}

TEST(Opponent, ReachDecisionsByHand) {
  const Opponent op(scripted(OpponentModel::kGaussian, 20));
  const Eigen::Vector2d prediction(-0.5, 0.0);  // 0.5 m from its ready position
  // 0.4 s of flight: 0.3 s of moving at 1 m/s puts it at (-0.7, 0).
  EXPECT_NEAR((op.position_at(prediction, 0.4) - Eigen::Vector2d(-0.7, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(op.reaches(prediction, 0.4, Eigen::Vector2d(-0.5, 0.1)));   // 0.2236 m away
  EXPECT_FALSE(op.reaches(prediction, 0.4, Eigen::Vector2d(-0.3, 0.0)));  // 0.4 m away
  // Faster than its reaction: it has not moved.
  EXPECT_EQ(op.position_at(prediction, 0.05), Eigen::Vector2d(-1.0, 0.0));
  // Long flights: it stops at the prediction.
  EXPECT_EQ(op.position_at(prediction, 5.0), prediction);
}

TEST(Opponent, NearestNeighbourPredictsWhatFollowedTheLatestChoice) {
  Opponent op(scripted(OpponentModel::kNearestNeighbour, 20));
  const Eigen::Vector2d a(-1.0, 0.5), b(-0.3, -0.5), c(-0.9, 0.3);
  // The robot alternates a, b, a, b, ...: after a the opponent expects b.
  for (int i = 0; i < 4; ++i) op.observe(i % 2 ? b : a);
  op.observe(a);
  EXPECT_EQ(op.predict(), b);
  op.observe(b);
  EXPECT_EQ(op.predict(), a);
  // After a choice it has never seen followed, the nearest earlier choice votes: c is nearest a.
  op.observe(c);
  EXPECT_EQ(op.predict(), b);
  // With one landing it predicts as the Gaussian opponent (that landing).
  Opponent fresh(scripted(OpponentModel::kNearestNeighbour, 20));
  fresh.observe(c);
  EXPECT_EQ(fresh.predict(), c);
}

TEST(Opponent, OptionsRejectUnknownKeysAndBadRanges) {
  EXPECT_THROW(OpponentOptions::from_json({{"sped", 1.0}}, "opp"), InputError);
  EXPECT_THROW(OpponentOptions::from_json({{"memory", 0}}, "opp"), InputError);
  EXPECT_THROW(OpponentOptions::from_json({{"reach", -1.0}}, "opp"), InputError);
  EXPECT_THROW(OpponentOptions::from_json({{"model", "psychic"}}, "opp"), InputError);
  const OpponentOptions o = OpponentOptions::from_json({{"speed", 2.0}, {"model", "nn"}}, "opp");
  EXPECT_EQ(o.speed, 2.0);
  EXPECT_EQ(o.model, OpponentModel::kNearestNeighbour);
  EXPECT_EQ(OpponentOptions::from_json(o.to_json(), "again").to_json(), o.to_json());
}

// One opponent wherever a user meets it: the documented preset holds the defaults the app and
// `rally` use without one.
TEST(Opponent, ThePresetFileHoldsTheDefaults) {
  const nlohmann::json preset = load_json_file(std::string(ES_SOURCE_DIR) + "/assets/presets/opponent.json");
  EXPECT_EQ(rally_preset_to_json(rally_preset_from_json(preset, "opponent.json")),
            rally_preset_to_json(RallySettings{}));
  EXPECT_THROW(rally_preset_from_json({{"oponent", nlohmann::json::object()}}, "typo"), InputError);
  EXPECT_THROW(rally_preset_from_json({{"adaptive", {{"gamma", 2.0}}}}, "gamma"), InputError);
}

// A small table tennis library: samples of the task's initial policy (nearly all are returned).
SkillLibrary table_tennis_library(int n) {
  SkillLibrary l;
  l.task = "table-tennis";
  l.task_options = nlohmann::json::object();
  const auto task = l.make_task();
  l.outcome_space = "landing-position";
  l.policy = task->initial_policy();
  Rng rng(5);
  l.theta = l.policy.sample(rng, n);
  l.outcome = Mat::Zero(n, 2);
  l.reward = Vec::Zero(n);
  l.iteration.assign(static_cast<std::size_t>(n), 0);
  return l;
}

TEST(Rally, AFixedChooserIsReachedEveryTimeOnceSeen) {
  const SkillLibrary l = table_tennis_library(8);
  RallySettings s;
  s.rallies = 30;
  s.chooser = ChooserKind::kFixed;
  s.opponent.memory = 5;
  const RallyResult r = run_rallies(l, s, nullptr);
  ASSERT_TRUE(r.screening.back().on_table) << "the policy mean must return the serve onto the table";
  EXPECT_EQ(r.summary.distinct_skills_played, 1);
  for (const RallyRecord& x : r.log) {
    EXPECT_EQ(x.skill, static_cast<int>(l.size()));
    EXPECT_TRUE(x.ball.on_table);
    if (x.rally >= s.opponent.memory) {
      EXPECT_TRUE(x.reached) << "rally " << x.rally;
    }
  }
  EXPECT_FALSE(r.log.front().reached) << "unseen, the return should beat an opponent waiting at its ready position";
}

TEST(Rally, TheSameSeedGivesTheSameLogForAnyThreadCount) {
  const SkillLibrary l = table_tennis_library(12);
  for (ChooserKind k : {ChooserKind::kRandom, ChooserKind::kAdaptive}) {
    RallySettings s;
    s.rallies = 40;
    s.chooser = k;
    s.opponent.model = OpponentModel::kNearestNeighbour;
    const std::string one = rally_log_csv(run_rallies(l, s, nullptr));
    ThreadPool pool(2);
    EXPECT_EQ(rally_log_csv(run_rallies(l, s, &pool)), one) << chooser_name(k);
    s.seed = 2;
    EXPECT_NE(rally_log_csv(run_rallies(l, s, &pool)), one) << chooser_name(k);
  }
}

TEST(Rally, RejectsALibraryOfAnotherTask) {
  SkillLibrary l;
  l.task = "reacher";
  l.task_options = nlohmann::json::object();
  l.policy = l.make_task()->initial_policy();
  l.theta = Mat::Zero(1, l.policy.dim());
  EXPECT_THROW(run_rallies(l, {}, nullptr), InputError);
  RallySettings zero;
  zero.rallies = 0;
  EXPECT_THROW(run_rallies(table_tennis_library(2), zero, nullptr), InputError);
}

}  // namespace
}  // namespace es
