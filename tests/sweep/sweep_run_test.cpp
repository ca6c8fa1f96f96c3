// Running shards, status and merge on a small sweep in a temporary directory: shards give the
// points of an unsharded run byte for byte, reruns only do what is missing, dead runs' locks and
// temporaries are seen for what they are, and the front is the non-dominated set.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/learning/experiment.hpp"
#include "engine/sweep/slurm_script.hpp"
#include "engine/sweep/sweep_merge.hpp"
#include "engine/sweep/sweep_runner.hpp"
#include "engine/sweep/sweep_status.hpp"
#include "tests/sweep/sweep_test_util.hpp"

namespace es {
namespace {

namespace fs = std::filesystem;
using test::preset_from;
using test::small_preset_json;
using test::TempDir;

SweepPlan plan_into(const SweepDirectory& dir) {
  const SweepPlan plan = make_plan(preset_from(small_preset_json()));
  fs::create_directories(dir.root());
  write_file_atomically(dir.plan_file(), plan.to_text());
  return plan;
}

RunOptions shard_options(std::uint64_t k, std::uint64_t n, int threads = 1) {
  RunOptions o;
  o.shard = {k, n};
  o.threads = threads;
  o.keep_last = 1;
  return o;
}

// front.csv without its last column, the wall time: what two runs of the same points share.
std::string without_wall_times(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) ++n;
  return n;
}

TEST(SweepShard, ParsesKOverNAndRejectsTheRest) {
  const Shard s = parse_shard("2/5");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  for (const char* bad : {"5/5", "1", "a/3", "-1/3", "1/0", "1/-2", "/3", "1/", "1.5/3"}) {
    EXPECT_THROW(parse_shard(bad), InputError) << bad;
  }
}

TEST(SweepShard, TakesKAndNFromASlurmArray) {
  std::map<std::string, std::string> env;
  const auto lookup = [&](const char* name) -> const char* {
    const auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  };
  EXPECT_FALSE(shard_from_slurm(lookup).has_value());
  env = {{"SLURM_ARRAY_TASK_ID", "7"}, {"SLURM_ARRAY_TASK_MIN", "5"}, {"SLURM_ARRAY_TASK_COUNT", "3"}};
  const auto s = shard_from_slurm(lookup);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->text(), "2/3");
  env["SLURM_ARRAY_TASK_ID"] = "8";  // --array=5,6,8: not consecutive
  EXPECT_THROW(shard_from_slurm(lookup), InputError);
  env.erase("SLURM_ARRAY_TASK_COUNT");
  EXPECT_THROW(shard_from_slurm(lookup), InputError);
}

TEST(SweepRun, ShardsGiveTheUnshardedRunsPointsAndMergeByteForByte) {
  TempDir tmp("sweep-shards");
  const SweepDirectory whole(tmp.path() / "whole"), split(tmp.path() / "split");
  const SweepPlan plan = plan_into(whole);
  plan_into(split);
  const RunSummary all = run_shard(whole, plan, shard_options(0, 1, 2));
  EXPECT_EQ(all.assigned, 6u);
  EXPECT_EQ(all.ran, 6u);
  EXPECT_TRUE(all.failures.empty());
  std::size_t assigned = 0;
  for (std::uint64_t k = 0; k < 3; ++k) {
    const RunSummary s = run_shard(split, plan, shard_options(k, 3));
    assigned += s.assigned;
    EXPECT_EQ(s.assigned, 2u);
    EXPECT_EQ(s.ran, 2u);
  }
  EXPECT_EQ(assigned, 6u);
  for (const auto& p : plan.points) {
    EXPECT_EQ(read_file(whole.point_dir(p.hash) / "curves.csv"), read_file(split.point_dir(p.hash) / "curves.csv"));
    EXPECT_EQ(read_file(whole.point_dir(p.hash) / "samples.json"), read_file(split.point_dir(p.hash) / "samples.json"));
  }
  // A point's run directory holds what `run` gives its configuration.
  const SweepPoint& p = plan.points[3];
  ExperimentHooks hooks;
  hooks.keep_last = 1;
  EXPECT_EQ(read_file(whole.point_dir(p.hash) / "curves.csv"), curves_csv(run_experiment(p.experiment(1), hooks)));
  const SweepMerge a = merge_sweep(whole, plan), b = merge_sweep(split, plan);
  EXPECT_EQ(without_wall_times(a.csv), without_wall_times(b.csv));
  EXPECT_EQ(a.front.dump(2), b.front.dump(2));
  EXPECT_EQ(merge_sweep(split, plan).csv, b.csv);  // the same points, the same bytes
  EXPECT_TRUE(a.missing.empty());
  // Nothing of the runs is left behind but the points.
  EXPECT_EQ(entries(whole.points_dir()), 6u);
  EXPECT_EQ(entries(whole.locks_dir()), 0u);
}

TEST(SweepRun, AStopFlagStartsNoNewPointAndTheRerunDoesTheRest) {
  TempDir tmp("sweep-stop");
  const SweepDirectory dir(tmp.path());
  const SweepPlan plan = plan_into(dir);
  std::atomic<bool> stop{true};
  RunOptions o = shard_options(0, 1);
  o.stop = &stop;
  const RunSummary none = run_shard(dir, plan, o);  // set before the first point: none starts
  EXPECT_EQ(none.ran, 0u);
  EXPECT_TRUE(dir.finished().empty());
  // Set while the first point runs (from the progress stream, as a Cancel mid-point): it is
  // finished and written, and no other starts.
  struct StopOnRunning : std::stringbuf {
    std::atomic<bool>* flag;
    explicit StopOnRunning(std::atomic<bool>* f) : flag(f) {}
    int sync() override {
      if (str().find("running id") != std::string::npos) flag->store(true);
      return 0;
    }
  };
  stop = false;
  StopOnRunning buf(&stop);
  std::ostream progress(&buf);
  o.progress = &progress;
  const RunSummary one = run_shard(dir, plan, o);
  EXPECT_EQ(one.ran, 1u);
  EXPECT_EQ(dir.finished().size(), 1u);
  EXPECT_EQ(entries(dir.locks_dir()), 0u);
  const RunSummary rest = run_shard(dir, plan, shard_options(0, 1));
  EXPECT_EQ(rest.skipped, 1u);
  EXPECT_EQ(rest.ran, 5u);
}

TEST(SweepRun, ARerunDoesOnlyWhatIsMissing) {
  TempDir tmp("sweep-rerun");
  const SweepDirectory dir(tmp.path());
  const SweepPlan plan = plan_into(dir);
  EXPECT_EQ(run_shard(dir, plan, shard_options(1, 2)).ran, 3u);
  const SweepStatus half = sweep_status(dir, plan, 60);
  EXPECT_FALSE(half.complete());
  EXPECT_EQ(half.done, (std::vector<std::uint64_t>{1, 3, 5}));
  EXPECT_EQ(half.missing, (std::vector<std::uint64_t>{0, 2, 4}));
  // A crash while writing point 2 left a staging directory (named as write_directory_atomically
  // names them, by a pid that is gone); a killed run left point 4's lock.
  const fs::path temp = dir.points_dir() / ("." + plan.points[2].hash + ".tmp.999999999.Ab3dE9");
  fs::create_directories(temp);
  write_file_atomically(temp / "summary.json", "{");
  fs::create_directories(dir.locks_dir());
  const nlohmann::json dead = {{"hash", plan.points[4].hash}, {"id", 4},          {"pid", 999999999},
                               {"host", host_name()},         {"started", 1.0e9}, {"updated", unix_now()}};
  write_file_atomically(dir.locks_dir() / (plan.points[4].hash + ".dead.lock"), dead.dump());
  const SweepStatus stale = sweep_status(dir, plan, 60);
  EXPECT_TRUE(stale.running.empty());
  EXPECT_EQ(stale.stale, (std::vector<std::uint64_t>{4}));
  const RunSummary rerun = run_shard(dir, plan, shard_options(0, 1));
  EXPECT_EQ(rerun.assigned, 6u);
  EXPECT_EQ(rerun.skipped, 3u);
  EXPECT_EQ(rerun.ran, 3u);
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_FALSE(fs::exists(dir.locks_dir() / (plan.points[4].hash + ".dead.lock")));  // its rerun took it away
  EXPECT_EQ(entries(dir.locks_dir()), 0u);
  EXPECT_TRUE(sweep_status(dir, plan, 60).complete());
  EXPECT_EQ(run_shard(dir, plan, shard_options(0, 1)).ran, 0u);
}

TEST(SweepStatus, ALiveLockIsRunningUntilItsHeartbeatIsStale) {
  TempDir tmp("sweep-status");
  const SweepDirectory dir(tmp.path());
  const SweepPlan plan = plan_into(dir);
  fs::create_directories(dir.locks_dir());
  const double now = unix_now();
  const nlohmann::json lock = {
      {"hash", plan.points[2].hash}, {"id", 2}, {"pid", 42}, {"host", "elsewhere"}, {"started", now - 100},
      {"updated", now - 30}};
  write_file_atomically(dir.locks_dir() / (plan.points[2].hash + ".elsewhere-42.lock"), lock.dump());
  const SweepStatus live = sweep_status(dir, plan, 60);
  ASSERT_EQ(live.running.size(), 1u);
  EXPECT_EQ(live.running[0].id, 2u);
  EXPECT_EQ(live.missing.size(), 5u);
  EXPECT_NE(live.text(now).find("running id 2 on elsewhere (pid 42)"), std::string::npos) << live.text(now);
  const SweepStatus stale = sweep_status(dir, plan, 20);
  EXPECT_TRUE(stale.running.empty());
  EXPECT_EQ(stale.missing.size(), 6u);
  EXPECT_EQ(stale.stale, (std::vector<std::uint64_t>{2}));
  EXPECT_EQ(id_ranges({0, 1, 2, 5, 7, 8}), "0-2,5,7-8");
}

TEST(SweepMerge, NonDominatedIsTheParetoSetOfRewardAndEntropy) {
  const double nan = std::nan("");
  //                 (1,1)  (2,0)  (0,2)  (.5,.5) (1,1)  (1,0)  (nan,9) (3,-1)
  const std::vector<double> reward = {1, 2, 0, 0.5, 1, 1, nan, 3};
  const std::vector<double> entropy = {1, 0, 2, 0.5, 1, 0, 9, -1};
  const std::vector<bool> front = non_dominated(reward, entropy);
  EXPECT_EQ(front, (std::vector<bool>{true, true, true, false, true, false, false, true}));
  // Brute force on a grid of ties.
  std::vector<double> r, h;
  for (int i = 0; i < 7; ++i) {
    for (int k = 0; k < 7; ++k) {
      r.push_back((i * 3) % 5);
      h.push_back((k * i + 2) % 4);
    }
  }
  const std::vector<bool> f = non_dominated(r, h);
  for (std::size_t i = 0; i < r.size(); ++i) {
    bool dominated = false;
    for (std::size_t k = 0; k < r.size(); ++k) {
      dominated = dominated || (r[k] >= r[i] && h[k] >= h[i] && (r[k] > r[i] || h[k] > h[i]));
    }
    EXPECT_EQ(f[i], !dominated) << i;
  }
}

TEST(SweepMerge, MeansAndStdsAcrossSeedsAndTheMissingPoints) {
  TempDir tmp("sweep-merge");
  const SweepDirectory dir(tmp.path());
  const SweepPlan plan = plan_into(dir);
  // Known numbers in place of runs: reward id, outcome entropy 10 - id; point 5 missing.
  for (const auto& p : plan.points) {
    if (p.id == 5) continue;
    const double x = static_cast<double>(p.id);
    const nlohmann::json summary = {{"last_iteration",
                                     {{"reward", {{"mean", x}, {"std", 0}}},
                                      {"policy_entropy", {{"mean", 2 * x}, {"std", 0}}},
                                      {"outcome_entropy", {{"mean", 10 - x}, {"std", 0}}},
                                      {"outcome_area_geomean", 0.5}}},
                                    {"wall_seconds", 1.25},
                                    {"config", {{"seed", p.seed}}}};
    fs::create_directories(dir.point_dir(p.hash));
    write_file_atomically(dir.point_dir(p.hash) / "summary.json", summary.dump());
  }
  const SweepMerge m = merge_sweep(dir, plan);
  EXPECT_EQ(m.missing, (std::vector<std::uint64_t>{5}));
  EXPECT_EQ(m.csv.substr(0, m.csv.find('\n')),
            "id,hash,algorithm,beta,replicate,seed,reward,policy_entropy,outcome_entropy,outcome_area,wall_seconds");
  EXPECT_NE(m.csv.find("\n0," + plan.points[0].hash + ",reps,,0," + std::to_string(plan.points[0].seed) +
                       ",0,0,10,0.5,1.25\n"),
            std::string::npos)
      << m.csv;
  EXPECT_NE(m.csv.find("\n2," + plan.points[2].hash + ",empowered,100,0,"), std::string::npos);
  const auto& settings = m.front["settings"];
  ASSERT_EQ(settings.size(), 3u);  // reps; empowered 100; empowered 1000
  EXPECT_EQ(settings[0]["setting"], nlohmann::json({{"algorithm", "reps"}}));
  EXPECT_EQ(settings[1]["reward"]["mean"], 2.5);  // ids 2 and 3
  EXPECT_EQ(settings[1]["reward"]["std"], 0.5);
  EXPECT_EQ(settings[1]["outcome_entropy"]["mean"], 7.5);
  EXPECT_EQ(settings[2]["seeds_done"], 1);
  EXPECT_EQ(settings[2]["complete"], false);
  EXPECT_EQ(settings[2]["reward"]["mean"], 4.0);
  // (0.5, 9.5), (2.5, 7.5), (4, 6): reward rises as entropy falls, all three on the front.
  EXPECT_EQ(m.front["front"], nlohmann::json::parse("[2, 1, 0]"));

  // A damaged summary (a metric null) and a summary of another seed are refused, naming them.
  const auto merge_error = [&] {
    try {
      merge_sweep(dir, plan);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const fs::path summary_file = dir.point_dir(plan.points[3].hash) / "summary.json";
  nlohmann::json summary = nlohmann::json::parse(read_file(summary_file));
  summary["last_iteration"]["outcome_entropy"]["mean"] = nullptr;
  write_file_atomically(summary_file, summary.dump());
  EXPECT_NE(merge_error().find("last_iteration.outcome_entropy.mean is missing or not a finite number"),
            std::string::npos)
      << merge_error();
  summary["last_iteration"]["outcome_entropy"]["mean"] = 7.0;
  summary["config"]["seed"] = plan.points[3].seed + 1;
  write_file_atomically(summary_file, summary.dump());
  EXPECT_NE(merge_error().find("(point 3) is not this point's run summary: its seed is not the plan's"),
            std::string::npos)
      << merge_error();
}

TEST(SlurmScript, AnArrayOverTheShardsThatCallsSweepRun) {
  SlurmOptions o;
  o.executable = "/opt/es/bin/empowered";
  o.sweep_dir = "/scratch/sweep";
  o.shards = 6;
  o.array_limit = 2;
  o.partition = "short";
  o.time = "1:00:00";
  o.cpus = 4;
  const std::string s = slurm_script(o);
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_NE(s.find("\n#SBATCH --array=0-5%2\n"), std::string::npos) << s;
  EXPECT_NE(s.find("\n#SBATCH --output=/scratch/sweep/logs/%A_%a.out\n"), std::string::npos);
  EXPECT_NE(s.find("\n#SBATCH --cpus-per-task=4\n"), std::string::npos);
  EXPECT_NE(s.find("\n#SBATCH --partition=short\n"), std::string::npos);
  EXPECT_NE(s.find("\n#SBATCH --time=1:00:00\n"), std::string::npos);
  EXPECT_NE(s.find("\nexec /opt/es/bin/empowered sweep run /scratch/sweep --shard \"${SLURM_ARRAY_TASK_ID}/6\" "
                   "--threads \"${SLURM_CPUS_PER_TASK:-4}\"\n"),
            std::string::npos)
      << s;
  o.array_limit.reset();
  EXPECT_NE(slurm_script(o).find("\n#SBATCH --array=0-5\n"), std::string::npos);
  o.time = "2h";
  EXPECT_THROW(slurm_script(o), InputError);
  o.time = "2-12:00";
  EXPECT_NO_THROW(slurm_script(o));
  o.partition = "a b";
  EXPECT_THROW(slurm_script(o), InputError);
  EXPECT_EQ(shell_quote("/a/b"), "/a/b");
  EXPECT_EQ(shell_quote("it's here"), "'it'\\''s here'");
}

}  // namespace
}  // namespace es
