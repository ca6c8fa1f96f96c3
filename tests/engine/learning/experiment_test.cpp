// Whole runs: determinism across thread counts, run directories, preset validation (the seeded
// regression values are in seeded_regression_test.cpp).
#include "engine/learning/experiment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/json_options.hpp"
#include "engine/learning/table_preset.hpp"
#include "engine/rally/rally.hpp"
#include "engine/sweep/sweep_plan.hpp"

namespace es {
namespace {

ExperimentConfig small_config(const std::string& algo, int threads) {
  ExperimentConfig c;
  c.algorithm = algo;
  c.update.beta = 1000;
  c.iterations = 4;
  c.samples = 20;
  c.trials = 2;
  c.threads = threads;
  c.seed = 7;
  return c;
}

TEST(Experiment, SameSeedSameNumbersForAnyThreadCount) {
  for (const std::string algo : {"reps", "empowered", "more"}) {
    const ExperimentResult a = run_experiment(small_config(algo, 1), {});
    const ExperimentResult b = run_experiment(small_config(algo, 2), {});
    ExperimentConfig one_trial = small_config(algo, 2);
    one_trial.trials = 1;  // fewer trials than threads: rollouts run in parallel instead
    const ExperimentResult c = run_experiment(one_trial, {});
    ASSERT_EQ(a.trials.size(), b.trials.size());
    for (std::size_t t = 0; t < a.trials.size(); ++t) {
      EXPECT_EQ(a.trials[t].theta, b.trials[t].theta) << algo;
      EXPECT_EQ(a.trials[t].rewards, b.trials[t].rewards) << algo;
      EXPECT_EQ(a.trials[t].final_policy.cov(), b.trials[t].final_policy.cov()) << algo;
    }
    EXPECT_EQ(a.trials[0].rewards, c.trials[0].rewards) << algo;
  }
}

TEST(Experiment, ABatchOfConfigurationsGivesEachOneItsOwnNumbers) {
  // The table command runs all rows' trials in one pool; each row must be what it is alone.
  std::vector<ExperimentConfig> configs = {small_config("reps", 1), small_config("empowered", 1),
                                           small_config("more", 1)};
  configs[1].trials = 3;
  const std::vector<ExperimentResult> batch = run_experiments(configs, 2, {});
  ASSERT_EQ(batch.size(), configs.size());
  for (std::size_t c = 0; c < configs.size(); ++c) {
    const ExperimentResult alone = run_experiment(configs[c], {});
    ASSERT_EQ(batch[c].trials.size(), alone.trials.size());
    for (std::size_t t = 0; t < alone.trials.size(); ++t) {
      EXPECT_EQ(batch[c].trials[t].rewards, alone.trials[t].rewards) << c;
      EXPECT_EQ(batch[c].trials[t].final_policy.cov(), alone.trials[t].final_policy.cov()) << c;
    }
    EXPECT_EQ(batch[c].policy_entropy.mean, alone.policy_entropy.mean);
  }
}

TEST(Experiment, OutcomeAreaGeometricMeanIsThatOfTheTrialsLastAreas) {
  ExperimentConfig c = small_config("empowered", 2);
  c.trials = 3;
  const ExperimentResult r = run_experiment(c, {});
  double log_sum = 0, sum = 0;
  for (const auto& t : r.trials) {
    ASSERT_GT(t.curve.back().outcome_area, 0.0);
    log_sum += std::log(t.curve.back().outcome_area);
    sum += t.curve.back().outcome_area;
  }
  EXPECT_NEAR(r.outcome_area_geomean, std::exp(log_sum / 3), 1e-12 * r.outcome_area_geomean);
  EXPECT_NEAR(r.outcome_area.mean, sum / 3, 1e-12 * sum);
  EXPECT_LE(r.outcome_area_geomean, r.outcome_area.mean * (1 + 1e-12));  // AM-GM
}

TEST(Experiment, DifferentSeedsDiffer) {
  ExperimentConfig a = small_config("reps", 1), b = a;
  b.seed = 8;
  EXPECT_NE(run_experiment(a, {}).trials[0].rewards, run_experiment(b, {}).trials[0].rewards);
}

TEST(Experiment, PresetsAreValidated) {
  const nlohmann::json ok = {{"algorithm", "reps"}, {"beta", 10}};
  EXPECT_NO_THROW(ExperimentConfig::from_json(ok, "test"));
  auto rejects = [](const nlohmann::json& j, const std::string& needle) {
    try {
      ExperimentConfig::from_json(j, "preset 'x.json'");
      ADD_FAILURE() << "accepted " << j.dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  rejects({{"epsilon", -1}}, "epsilon");
  rejects({{"wml_regularization", "shrink"}}, "wml_regularization");
  rejects({{"variance_floor", -1e-12}}, "variance_floor");
  rejects({{"variance_floor", 1.0}}, "variance_floor");
  rejects({{"beta", -5}}, "beta");
  rejects({{"samples", 0}}, "samples");
  rejects({{"sampels", 10}}, "sampels");
  rejects({{"algorithm", "ppo"}}, "ppo");
  rejects({{"task", "juggling"}}, "juggling");
  rejects({{"beta", "lots"}}, "beta");
  rejects({{"integration_domain", "everywhere"}}, "integration_domain");
  EXPECT_THROW(load_json_file("/no/such/preset.json"), InputError);
  const auto path = std::filesystem::temp_directory_path() / "es_broken_preset.json";
  write_file_atomically(path, "{\"beta\": 1,");
  EXPECT_THROW(load_json_file(path.string()), InputError);
}

TEST(Experiment, EveryShippedPresetLoads) {
  for (const auto& entry : std::filesystem::directory_iterator(std::string(ES_SOURCE_DIR) + "/assets/presets")) {
    const nlohmann::json j = load_json_file(entry.path().string());
    if (TablePreset::is_table(j)) {
      const TablePreset t = TablePreset::parse(j, entry.path().string());
      for (std::size_t i = 0; i < t.rows.size(); ++i) EXPECT_NO_THROW(t.row_config(i)) << t.rows[i].label;
    } else if (j.contains("opponent")) {  // a rally preset
      EXPECT_NO_THROW(rally_preset_from_json(j, entry.path().string())) << entry.path();
    } else if (j.contains("axes")) {  // a sweep preset: planning it checks every point's configuration
      EXPECT_NO_THROW(make_plan(SweepPreset::load(entry.path().string()))) << entry.path();
    } else {
      EXPECT_NO_THROW(ExperimentConfig::from_json(j, entry.path().string()));
    }
  }
}

TEST(Experiment, KeepsTheLastIterationsAndEveryKthOnesSamples) {
  ExperimentConfig c = small_config("empowered", 1);
  c.iterations = 7;
  c.trials = 1;
  ExperimentHooks hooks;
  hooks.keep_last = 3;
  hooks.record_every = 2;
  const ExperimentResult r = run_experiment(c, hooks);
  const auto& rec = r.trials[0].recorded;
  std::vector<int> its;
  for (const auto& x : rec) its.push_back(x.iteration);
  EXPECT_EQ(its, (std::vector<int>{0, 2, 4, 5, 6}));
  EXPECT_EQ(rec.back().theta, r.trials[0].theta);
  EXPECT_EQ(rec.back().outcomes, r.trials[0].outcomes);
  // The numbers do not depend on what is kept.
  ExperimentHooks none;
  none.keep_last = 1;
  const ExperimentResult plain = run_experiment(c, none);
  EXPECT_EQ(plain.trials[0].recorded.size(), 1u);
  EXPECT_EQ(plain.trials[0].theta, r.trials[0].theta);
  // samples.json carries them.
  const nlohmann::json j = samples_json(r);
  ASSERT_EQ(j["trials"][0]["recorded"].size(), 5u);
  EXPECT_EQ(j["trials"][0]["recorded"][1]["iteration"], 2);
  EXPECT_EQ(mat_from_json(j["trials"][0]["recorded"][1]["theta"]), rec[1].theta);
  EXPECT_EQ(j["trials"][0]["recorded"][1]["update"]["centers"].size(), 20u);
}

TEST(Experiment, WritesARunDirectory) {
  const auto dir = std::filesystem::temp_directory_path() / "es_run_dir_test";
  std::filesystem::remove_all(dir);
  ExperimentConfig c = small_config("empowered", 2);
  std::vector<std::string> dump;
  ExperimentHooks hooks;
  hooks.dump = true;
  const ExperimentResult r = run_experiment(c, hooks, &dump);
  write_run_directory(r, dir.string());

  // summary.json: the configuration (loadable as a preset, giving the same run) and the
  // last-iteration statistics of the result.
  const nlohmann::json summary = load_json_file((dir / "summary.json").string());
  const ExperimentConfig again = ExperimentConfig::from_json(summary["config"], "summary.json");
  EXPECT_EQ(again.to_json()["seed"], c.seed);
  EXPECT_EQ(again.iterations, c.iterations);
  EXPECT_EQ(again.update.beta, c.update.beta);
  EXPECT_EQ(summary["config"]["outcome"], "middle-joint");
  const auto& last = summary["last_iteration"];
  EXPECT_EQ(last["policy_entropy"]["mean"].get<double>(), r.policy_entropy.mean);
  EXPECT_EQ(last["reward"]["std"].get<double>(), r.reward.std);
  EXPECT_EQ(last["outcome_area_geomean"].get<double>(), r.outcome_area_geomean);

  // curves.csv: one row per trial and iteration, every number as the result holds it.
  std::ifstream csv(dir / "curves.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line,
            "trial,iteration,policy_entropy,outcome_entropy,reward_mean,reward_std,kl,eta,ess,outcome_entropy_knn,"
            "outcome_area");
  int rows = 0;
  while (std::getline(csv, line)) {
    std::stringstream ss(line);
    std::vector<double> v;
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 11u) << line;
    const int t = static_cast<int>(v[0]), i = static_cast<int>(v[1]);
    ASSERT_LT(t, c.trials);
    ASSERT_LT(i, c.iterations);
    const IterationMetrics& m = r.trials[static_cast<std::size_t>(t)].curve[static_cast<std::size_t>(i)];
    EXPECT_EQ(v[2], m.policy_entropy);
    EXPECT_EQ(v[4], m.reward_mean);
    EXPECT_EQ(v[6], m.kl);
    EXPECT_EQ(v[10], m.outcome_area);
    ++rows;
  }
  EXPECT_EQ(rows, c.trials * c.iterations);

  // samples.json: the last iteration's samples of every trial, and the learned density record.
  const nlohmann::json samples = load_json_file((dir / "samples.json").string());
  ASSERT_EQ(samples["trials"].size(), static_cast<std::size_t>(c.trials));
  for (int t = 0; t < c.trials; ++t) {
    const auto& js = samples["trials"][static_cast<std::size_t>(t)];
    const TrialResult& tr = r.trials[static_cast<std::size_t>(t)];
    EXPECT_EQ(js["iteration"], c.iterations - 1);
    EXPECT_EQ(mat_from_json(js["theta"]), tr.theta);
    EXPECT_EQ(mat_from_json(js["outcome"]), tr.outcomes);
    EXPECT_EQ(vec_from_json(js["reward"]), tr.rewards);
    EXPECT_EQ(js["theta"].size(), static_cast<std::size_t>(c.samples));
    EXPECT_EQ(js["theta"][0].size(), 30u);
    EXPECT_EQ(js["last_update"]["beta"].get<double>(), c.update.beta * 1e-3);  // the dual's, in reward units
    EXPECT_EQ(js["last_update"]["centers"].size(), 20u);
  }

  // The dump: one record per update, normalised weights, everything needed to re-solve it.
  ASSERT_EQ(dump.size(), static_cast<std::size_t>(c.trials * c.iterations));
  const auto rec = nlohmann::json::parse(dump[0]);
  double sum = 0;
  for (double w : rec["weights"]) sum += w;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_EQ(rec["theta"].size(), 20u);
  EXPECT_EQ(rec["centers"].size(), 20u);
  EXPECT_EQ(rec["dual_beta"].get<double>(), c.update.beta * 1e-3);
  for (const char* key : {"trial", "iteration", "algorithm", "beta", "epsilon", "reward", "outcome", "bandwidths",
                          "domain", "eta", "mu", "dual", "kl", "mean_old", "cov_old", "mean_new", "cov_new"}) {
    EXPECT_TRUE(rec.contains(key)) << key;
  }
}

// A run whose numbers go non-finite stops at that iteration, naming it and the cause: here every
// middle-joint outcome lands on the same corner of a tiny, far-away domain box, so the outcomes'
// Gaussian fit has no volume (entropy -inf).
TEST(Experiment, ARunThatGoesNonFiniteStopsNamingTheIterationAndTheCause) {
  ExperimentConfig c = small_config("empowered", 2);
  c.task_options = {{"middle_joint_lo", {100, 100}}, {"middle_joint_hi", {100.01, 100.01}}};
  for (const int threads : {1, 2}) {
    c.threads = threads;
    try {
      run_experiment(c, {});
      ADD_FAILURE() << "a run with an outcome entropy of -inf went through";
    } catch (const NumericalError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("trial 0, iteration 0"), std::string::npos) << what;
      EXPECT_NE(what.find("outcome entropy is -inf"), std::string::npos) << what;
    }
  }
}

// Nothing a run directory's readers would refuse is written: JSON has no -inf (it becomes null).
TEST(Experiment, ARunDirectoryIsNeverWrittenWithNonFiniteNumbers) {
  const auto dir = std::filesystem::temp_directory_path() / "es_non_finite_run";
  std::filesystem::remove_all(dir);
  ExperimentResult r = run_experiment(small_config("reps", 1), {});
  r.trials[1].curve[2].outcome_entropy = -INFINITY;
  try {
    write_run_directory(r, dir.string());
    ADD_FAILURE() << "written";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("trial 1, iteration 2: the outcome entropy is -inf"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir));

  // The samples of a recorded iteration are written too, and checked as well.
  ExperimentResult recorded = run_experiment(small_config("reps", 1), {});
  ASSERT_FALSE(recorded.trials[0].recorded.empty());
  recorded.trials[0].recorded.front().rewards[3] = NAN;
  EXPECT_THROW(write_run_directory(recorded, dir.string()), NumericalError);
  EXPECT_FALSE(std::filesystem::exists(dir));
}

// A run directory is replaced as a whole, and only if it holds nothing but a run's files.
TEST(Experiment, ARunDirectoryIsReplacedWholeAndNeverOverAUsersFiles) {
  const auto dir = std::filesystem::temp_directory_path() / "es_whole_run";
  std::filesystem::remove_all(dir);
  const ExperimentResult a = run_experiment(small_config("reps", 1), {});
  ExperimentConfig other = small_config("reps", 1);
  other.trials = 1;
  const ExperimentResult b = run_experiment(other, {});
  write_run_directory(a, dir.string(), {{"dump.jsonl", "{}\n"}});
  write_run_directory(b, dir.string());
  EXPECT_FALSE(std::filesystem::exists(dir / "dump.jsonl"));  // gone with the old directory
  const nlohmann::json samples = nlohmann::json::parse(read_file(dir / "samples.json"));
  EXPECT_EQ(samples["trials"].size(), 1u);
  write_file_atomically(dir / "notes.txt", "mine");
  EXPECT_THROW(write_run_directory(a, dir.string()), InputError);
  EXPECT_EQ(read_file(dir / "notes.txt"), "mine");
  EXPECT_TRUE(is_run_directory_entry(dir / "summary.json"));
  EXPECT_TRUE(is_run_directory_entry(dir / ".curves.csv.tmp.123.abcdef"));
  EXPECT_FALSE(is_run_directory_entry(dir / "notes.txt"));
}

// The learner's warnings are counted by kind, the numbers in them blanked out.
TEST(Experiment, WarningsAreCountedByKind) {
  EXPECT_EQ(warning_kind("3 sample(s) failed at 0.25 and -1e-3 (x2)"), "# sample(s) failed at # and # (x#)");
  EXPECT_EQ(warning_kind("eq. 7 dual did not converge (gradient 0.015996); REPS weights used"),
            "eq. # dual did not converge (gradient #); REPS weights used");
  ExperimentResult r;
  r.trials.resize(2);
  r.trials[0].warning_kinds[warning_kind("gradient 0.1")] = {"gradient 0.1", 0, 3, 2};
  r.trials[1].warning_kinds[warning_kind("gradient 0.1")] = {"gradient 0.7", 1, 0, 5};
  const auto lines = warning_lines(warning_kinds(r));
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "gradient 0.1 (7 times; first in trial 0, iteration 3)");
}

}  // namespace
}  // namespace es
