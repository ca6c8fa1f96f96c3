// `empowered library build --run DIR --out LIB.json`: a skill library (engine/library) from a
// run directory: one trial's final policy and the samples of its last recorded iterations.
#include <algorithm>
#include <iostream>

#include "app/commands/commands.hpp"
#include "app/commands/flag_values.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/limits.hpp"
#include "engine/library/skill_library.hpp"
#include "ui/data/run_data.hpp"
#include "ui/data/scenes.hpp"

namespace es::app {
namespace {

SkillLibrary library_from_run(const ui::RunData& run, int trial, int iterations) {
  if (trial < 0 || trial >= static_cast<int>(run.trials.size())) {
    throw InputError("--trial " + std::to_string(trial) + ": the run has trials 0.." +
                     std::to_string(run.trials.size() - 1));
  }
  const ui::TrialSamples& last = run.trials[static_cast<std::size_t>(trial)];
  if (last.policy_mean.size() == 0 || last.policy_cov.size() == 0) {
    throw InputError(run.dir.string() + "/samples.json has no final policy (policy_mean, policy_cov) for trial " +
                     std::to_string(trial) + "; rerun it with this version of `empowered run`");
  }
  SkillLibrary l;
  l.task = run.task;
  l.task_options = run.config.value("task_options", nlohmann::json::object());
  l.outcome_space = run.outcome_space;
  l.algorithm = run.algorithm;
  l.beta = run.beta;
  l.source = run.dir.string();
  auto g = Gaussian::make_repaired(last.policy_mean, last.policy_cov);
  if (!g) throw InputError(run.dir.string() + ": the final policy's covariance is not a covariance");
  l.policy = *g;
  std::vector<int> its = run.sample_iterations(trial);
  if (static_cast<int>(its.size()) > iterations) its.erase(its.begin(), its.end() - iterations);
  Eigen::Index rows = 0;
  for (int it : its) rows += ui::trial_samples(run, trial, it).theta.rows();
  l.theta.resize(rows, last.theta.cols());
  l.outcome.resize(rows, last.outcome.cols());
  l.reward.resize(rows);
  Eigen::Index at = 0;
  for (int it : its) {
    const ui::TrialSamples& s = ui::trial_samples(run, trial, it);
    const Eigen::Index n = s.theta.rows();
    l.theta.middleRows(at, n) = s.theta;
    l.outcome.middleRows(at, n) = s.outcome;
    l.reward.segment(at, n) = s.reward;
    l.iteration.insert(l.iteration.end(), static_cast<std::size_t>(n), it);
    at += n;
  }
  if (static_cast<int>(its.size()) < iterations) {
    std::cerr << "note: the run kept the samples of " << its.size() << " iteration(s) of trial " << trial
              << "; the library holds those (`run --keep-last N` keeps more)\n";
  }
  return l;
}

}  // namespace

void add_library_command(CLI::App& app) {
  auto* library = app.add_subcommand("library", "Skill libraries: skills to pick by their outcome (select, rally)");
  library->require_subcommand(1);
  auto* build = library->add_subcommand("build", "Build a skill library from a run directory");
  struct Options {
    std::string run, out, trial = "0", iterations = "10";
  };
  auto o = std::make_shared<Options>();
  build->add_option("--run", o->run, "run directory written by `empowered run`")->required();
  build->add_option("--out", o->out, "library file to write (JSON)")->required();
  build->add_option("--trial", o->trial, "which trial's skills")->capture_default_str();
  build->add_option("--iterations", o->iterations, "samples of the last N recorded iterations")->capture_default_str();
  build->callback([o] {
    const int trial = static_cast<int>(integer_flag("--trial", o->trial, 0, limits::kMaxTrials - 1));
    const int iterations = static_cast<int>(integer_flag("--iterations", o->iterations, 1, limits::kMaxIterations));
    check_writable_file(o->out, "--out");
    const ui::RunData run = ui::load_run(o->run);
    const SkillLibrary l = library_from_run(run, trial, iterations);
    write_library(o->out, l);
    std::cout << "library of " << l.size() << " skills (" << l.task << ", " << l.algorithm << ", outcome "
              << l.outcome_space << ", iterations " << l.iteration.front() << ".." << l.iteration.back() << ")\nwrote "
              << o->out << "\n";
  });
}

}  // namespace es::app
