// One definition of a run's settings: the task's paper defaults, presets, table rows and overlays,
// integers that are not wrapped on the way in, and beta in the paper's units on every task.
#include "engine/learning/experiment_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "engine/core/error.hpp"
#include "engine/core/limits.hpp"
#include "engine/learning/learner.hpp"
#include "engine/learning/table_preset.hpp"
#include "engine/tasks/task_registry.hpp"

namespace es {
namespace {

void expect_rejected(const nlohmann::json& j, const std::string& needle) {
  try {
    ExperimentConfig::from_json(j, "preset 'x.json'");
    ADD_FAILURE() << "accepted " << j.dump();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("x.json"), std::string::npos) << e.what();
  }
}

TEST(ExperimentConfig, DefaultsAreThePapersExperimentOnEachTask) {
  const ExperimentConfig reacher;
  EXPECT_EQ(reacher.to_json(), ExperimentConfig::for_task("reacher").to_json());
  EXPECT_EQ(reacher.task, "reacher");
  EXPECT_EQ(reacher.outcome_space(), "middle-joint");
  EXPECT_DOUBLE_EQ(reacher.update.epsilon, 0.5);
  EXPECT_EQ(reacher.iterations, 75);
  EXPECT_EQ(reacher.samples, 50);
  EXPECT_EQ(reacher.trials, 5);

  const ExperimentConfig tt = ExperimentConfig::from_json({{"task", "table-tennis"}}, "test");
  EXPECT_EQ(tt.outcome_space(), "landing-position");
  EXPECT_DOUBLE_EQ(tt.update.epsilon, 0.3);
  EXPECT_DOUBLE_EQ(tt.update.beta, 100);
  EXPECT_EQ(tt.iterations, 100);
  // Explicit keys win over the task's defaults.
  const ExperimentConfig tt2 = ExperimentConfig::from_json({{"task", "table-tennis"}, {"epsilon", 0.2}}, "test");
  EXPECT_DOUBLE_EQ(tt2.update.epsilon, 0.2);
  EXPECT_THROW(ExperimentConfig::for_task("juggling"), InputError);
}

// A run without a preset gives the table's rows: each row of a shipped table is the task's
// defaults with only the row's algorithm and beta (and the base's outcome space) set.
TEST(ExperimentConfig, TableRowsAreTheTasksDefaultsWithTheirAlgorithmAndBeta) {
  for (const char* name : {"reacher_table1.json", "table_tennis_table2.json"}) {
    const TablePreset t = TablePreset::load(std::string(ES_SOURCE_DIR) + "/assets/presets/" + name);
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      const ExperimentConfig row = t.row_config(i);
      nlohmann::json flags = {{"task", row.task}, {"algorithm", row.algorithm}};
      if (t.rows[i].config.contains("beta")) flags["beta"] = row.update.beta;
      ExperimentConfig plain = ExperimentConfig::from_json(flags, "flags");
      plain.outcome = row.outcome;  // the preset names the default space explicitly
      plain.threads = row.threads;
      if (!t.rows[i].config.contains("beta")) plain.update.beta = row.update.beta;  // unused by REPS/MORE
      EXPECT_EQ(plain.to_json(), row.to_json()) << name << " row " << t.rows[i].label;
    }
  }
}

TEST(ExperimentConfig, IntegersAreNeverWrapped) {
  expect_rejected({{"iterations", 4294967298LL}}, "iterations");
  expect_rejected({{"samples", 4294967306LL}}, "samples");
  expect_rejected({{"trials", -1}}, "trials");
  expect_rejected({{"iterations", 2.5}}, "iterations");
  expect_rejected({{"seed", -1}}, "seed");
  // Seeds are 64-bit: kept whole, not truncated to int.
  for (const std::uint64_t seed : {std::uint64_t{4294967297}, std::uint64_t{3000000000}, ~std::uint64_t{0}}) {
    const ExperimentConfig c = ExperimentConfig::from_json({{"seed", seed}}, "test");
    EXPECT_EQ(c.seed, seed);
    EXPECT_EQ(c.to_json()["seed"].get<std::uint64_t>(), seed);
  }
  EXPECT_NE(ExperimentConfig::from_json({{"seed", std::uint64_t{4294967297}}}, "t").seed, 1u);
}

TEST(ExperimentConfig, EpsilonMustBeBelowLogSamplesForSampleWeights) {
  expect_rejected({{"algorithm", "reps"}, {"samples", 10}, {"epsilon", std::log(10.0)}}, "log(samples)");
  expect_rejected({{"algorithm", "empowered"}, {"samples", 4}, {"epsilon", 1.4}}, "log(samples)");
  EXPECT_NO_THROW(ExperimentConfig::from_json({{"algorithm", "reps"}, {"samples", 10}, {"epsilon", 2.0}}, "t"));
  // MORE bounds the KL of Gaussians, not of sample weights.
  EXPECT_NO_THROW(ExperimentConfig::from_json({{"algorithm", "more"}, {"samples", 10}, {"epsilon", 3.0}}, "t"));
}

// Counts and sizes have caps (engine/core/limits.hpp) and numbers ranges: past them a run would
// hang, exhaust memory or learn nothing (every update falling back, entropies of -inf).
TEST(ExperimentConfig, CountsSizesAndSettingsHaveCaps) {
  using namespace limits;
  expect_rejected({{"threads", kMaxThreads + 1}}, "'threads' must be at most 256");
  expect_rejected({{"threads", 100000}}, "threads");
  expect_rejected({{"samples", kMinSamples - 1}}, "'samples' must be at least 4");
  expect_rejected({{"samples", kMaxSamples + 1}}, "samples");
  expect_rejected({{"iterations", kMaxIterations + 1}}, "iterations");
  expect_rejected({{"trials", kMaxTrials + 1}}, "trials");
  expect_rejected({{"features", kMaxFeatures + 1}}, "features");
  expect_rejected({{"cells_2d", 2}}, "cells_2d");
  expect_rejected({{"cells_2d", kMaxCells2d + 1}}, "cells_2d");
  expect_rejected({{"cells_1d", 2}}, "cells_1d");
  expect_rejected({{"more_pool", 1000000000}}, "more_pool");
  expect_rejected({{"beta", 1e308}}, "'beta' must be in [0, 1e+08]");
  expect_rejected({{"algorithm", "more"}, {"epsilon", 1e6}}, "epsilon");
  expect_rejected({{"more_h0", 1e308}}, "more_h0");
  expect_rejected({{"more_ridge", 1e308}}, "more_ridge");
  expect_rejected({{"domain_margin", 1e308}}, "domain_margin");
  expect_rejected({{"epsilon", 1e-320}, {"beta", 1e-320}, {"more_gamma", 0}}, "more_gamma");
  // At the caps themselves a configuration is valid.
  EXPECT_NO_THROW(ExperimentConfig::from_json({{"threads", kMaxThreads},
                                               {"samples", kMinSamples},
                                               {"cells_2d", kMinCells2d},
                                               {"cells_1d", kMinCells1d},
                                               {"beta", kMaxBeta}},
                                              "t"));
  // Changed in code (the app) and checked again: the same ranges.
  ExperimentConfig c;
  c.threads = 1000;
  EXPECT_THROW(c.validate(), InputError);
  c = ExperimentConfig();
  c.update.cells_2d = 2;
  EXPECT_THROW(c.validate(), InputError);
}

// Every option of every task has a stated range, checked before the world is built: 1e308 (and
// -1e308) anywhere is rejected naming the option, not found by a Box2D assertion or as NaN in the
// curves.
TEST(TaskOptions, EveryNumberOfEveryTaskHasARange) {
  for (const auto& entry : task_registry()) {
    const nlohmann::json options = make_task(entry.name, nlohmann::json::object())->options();
    int checked = 0;
    for (const auto& [key, value] : options.items()) {
      std::vector<nlohmann::json> hostile;
      if (value.is_number_integer()) {
        hostile = {4294967299LL, -4294967299LL, 1000000000};
      } else if (value.is_number()) {
        hostile = {1e308, -1e308};
      } else if (value.is_array() && !value.empty() && value[0].is_number()) {
        for (const double x : {1e308, -1e308}) {
          nlohmann::json v = value;
          v[0] = x;
          hostile.push_back(v);
        }
      } else {
        continue;  // obstacles: their own test below
      }
      ++checked;
      for (const auto& h : hostile) {
        try {
          make_task(entry.name, {{key, h}});
          ADD_FAILURE() << entry.name << " accepted " << key << " = " << h.dump();
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
        }
      }
    }
    EXPECT_GT(checked, 15) << entry.name;
  }
  // Obstacles: a count cap and ranges for each field.
  nlohmann::json many = nlohmann::json::array();
  for (int i = 0; i <= limits::kMaxReacherObstacles; ++i) many.push_back({{"center", {2, 0}}});
  EXPECT_THROW(make_task("reacher", {{"obstacles", many}}), InputError);
  for (const nlohmann::json& bad :
       {nlohmann::json{{"center", {1e308, 0}}}, nlohmann::json{{"radius", 1e308}}, nlohmann::json{{"radius", 1e-320}},
        nlohmann::json{{"shape", "box"}, {"half_extents", {1e308, 1}}},
        nlohmann::json{{"shape", "box"}, {"angle", 1e308}}}) {
    EXPECT_THROW(make_task("reacher", {{"obstacles", {bad}}}), InputError) << bad.dump();
  }
  // Values at the physical extremes the ranges allow still build and roll out finitely.
  auto task = make_task("reacher", {{"link_length", 100.0}, {"dt", 1e-4}, {"steps", 5}, {"distance_cost", 1e9}});
  const Rollout r = task->rollout(task->initial_policy().mean(), 0, false);
  EXPECT_TRUE(std::isfinite(r.reward));
}

// Parameters far in the tails (a policy of huge variance) fail their rollout with the penalty
// reward: Box2D never sees a pose it would assert on.
TEST(TaskOptions, AReacherRolloutWithHugeParametersFailsInsteadOfAborting) {
  auto task = make_task("reacher", nlohmann::json::object());
  for (const double x : {1e30, -1e300, 1e308}) {
    const Rollout r = task->rollout(Vec::Constant(task->parameter_dim(), x), 0, false);
    EXPECT_FALSE(r.valid) << x;
    EXPECT_TRUE(std::isfinite(r.reward));
  }
}

TEST(ExperimentConfig, OverlayDropsTaskSpecificKeysWhenTheTaskChanges) {
  const nlohmann::json base = {
      {"task", "reacher"}, {"outcome", "end-effector"}, {"task_options", {{"links", 4}}}, {"epsilon", 0.7}};
  const nlohmann::json same = overlay_config(base, {{"beta", 10}});
  EXPECT_EQ(same["outcome"], "end-effector");
  EXPECT_EQ(same["task_options"]["links"], 4);
  EXPECT_EQ(same["beta"], 10);
  const nlohmann::json other = overlay_config(base, {{"task", "table-tennis"}});
  EXPECT_FALSE(other.contains("outcome"));
  EXPECT_FALSE(other.contains("task_options"));
  EXPECT_EQ(other["epsilon"], 0.7);
  EXPECT_NO_THROW(ExperimentConfig::from_json(other, "t"));
}

TEST(TablePreset, RejectsLabelsThatCollideAsFoldersAndBrokenRows) {
  auto rejects = [](const nlohmann::json& rows, const std::string& needle) {
    try {
      TablePreset::parse({{"rows", rows}}, "t.json");
      ADD_FAILURE() << "accepted " << rows.dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  rejects({{{"label", "Empowered beta=100"}}, {{"label", "Empowered beta 100"}}}, "both make the folder");
  rejects({{{"label", ""}}}, "needs at least one");
  rejects({{{"label", "\xc3\xa9\xc3\xa8"}}}, "needs at least one");
  rejects({{{"label", "a"}, {"colour", 1}}}, "colour");
  rejects({{{"label", "a"}, {"config", {{"beta", -1}}}}}, "beta");
  rejects({{{"label", "a"}, {"paper", {{"reward", {1}}}}}}, "[mean, std]");
  rejects(nlohmann::json::array(), "non-empty");
  EXPECT_EQ(folder_name("Empowered beta=100"), "empowered_beta_100");
  const TablePreset t = TablePreset::parse({{"rows", {{{"label", "A"}}, {{"label", "B"}}}}}, "t.json");
  EXPECT_EQ(t.find("B"), 1u);
  EXPECT_THROW(t.find("C"), InputError);
}

// The user's beta reaches the dual multiplied by the task's beta_unit: beta = 1000 with the
// reacher's 1e-3 is exactly beta = 1 with a unit of 1.
TEST(Learner, BetaIsInThePapersUnitsAndTheTaskConvertsIt) {
  auto run = [](double beta, double beta_unit) {
    auto task = std::shared_ptr<const Task>(make_task("reacher", {{"beta_unit", beta_unit}}));
    Learner learner(task, "empowered", "middle-joint", 20, 5, 0);
    UpdateSettings s;
    s.beta = beta;
    s.epsilon = 0.5;
    IterationResult it = learner.step(s, nullptr, false);
    it = learner.step(s, nullptr, false);
    return it;
  };
  const IterationResult a = run(1000, 1e-3), b = run(1, 1.0), c = run(1000, 1.0);
  EXPECT_DOUBLE_EQ(a.report.beta, 1.0);
  EXPECT_DOUBLE_EQ(c.report.beta, 1000.0);
  EXPECT_EQ(a.policy_after.mean(), b.policy_after.mean());
  EXPECT_EQ(a.policy_after.cov(), b.policy_after.cov());
  EXPECT_NE(a.policy_after.mean(), c.policy_after.mean());
}

// Outcomes beyond the bounded outcome space are projected into it once, for the update, the
// metrics and the files alike.
TEST(Learner, OutcomesAreProjectedIntoTheBoundedDomain) {
  OutcomeSpace space;
  space.dim = 2;
  space.lo = Eigen::Vector2d(-1, 0);
  space.hi = Eigen::Vector2d(1, 2);
  EXPECT_EQ(bounded_outcome(Eigen::Vector2d(3, -1), space), Vec(Eigen::Vector2d(1, 0)));
  EXPECT_EQ(bounded_outcome(Eigen::Vector2d(0.5, 1), space), Vec(Eigen::Vector2d(0.5, 1)));
  EXPECT_EQ(bounded_outcome(Eigen::Vector2d(NAN, 1), space), Vec(Eigen::Vector2d(-1, 0)));
  EXPECT_EQ(bounded_outcome(Vec::Zero(3), space), Vec(Eigen::Vector2d(-1, 0)));
}

}  // namespace
}  // namespace es
