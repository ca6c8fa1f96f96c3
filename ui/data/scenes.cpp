#include "ui/data/scenes.hpp"

#include <algorithm>
#include <thread>

#include "engine/core/error.hpp"
#include "engine/core/limits.hpp"
#include "engine/core/rng.hpp"
#include "engine/tasks/task_registry.hpp"

namespace es::ui {

std::unique_ptr<Task> task_for_run(const RunData& run) {
  return make_task(run.task, run.config.value("task_options", nlohmann::json::object()));
}

const TrialSamples& trial_samples(const RunData& run, int trial, int iteration) {
  const TrialSamples* last = nullptr;
  for (const auto& t : run.trials) {
    if (t.trial == trial) last = &t;
  }
  if (!last) {
    throw InputError("run " + run.dir.string() + " has no trial " + std::to_string(trial) + " (trials 0.." +
                     std::to_string(run.trials.size() - 1) + ")");
  }
  if (iteration < 0 || iteration == last->iteration) return *last;
  for (const auto& r : run.recorded) {
    if (r.trial == trial && r.iteration == iteration) return r;
  }
  std::string kept;
  for (const int i : run.sample_iterations(trial)) kept += (kept.empty() ? "" : ", ") + std::to_string(i);
  throw InputError("run " + run.dir.string() + " keeps the samples of iterations " + kept + " of trial " +
                   std::to_string(trial) + " (asked for " + std::to_string(iteration) +
                   "; `run --keep-last N --record-every K` keeps more)");
}

std::size_t trace_threads(std::size_t n) {
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  return std::clamp<std::size_t>(std::min(cores, n), 1, static_cast<std::size_t>(limits::kMaxThreads));
}

std::unique_ptr<ThreadPool> trace_pool(std::size_t n, const ThreadFactory& factory) {
  try {
    return std::make_unique<ThreadPool>(trace_threads(n), factory);
  } catch (const std::runtime_error&) {
    return std::make_unique<ThreadPool>(1);  // starts no worker, so it cannot fail
  }
}

std::uint64_t rollout_seed(const RunData& run, int trial, int iteration, int sample) {
  const std::uint64_t trial_seed = mix_seed(run.seed, static_cast<std::uint64_t>(trial));
  return mix_seed(mix_seed(trial_seed, static_cast<std::uint64_t>(iteration)), static_cast<std::uint64_t>(sample));
}

std::string run_scene_title(const RunData& run, int trial, int iteration, const std::string& caption) {
  return run.label() + ": " + caption + ", iteration " + std::to_string(trial_samples(run, trial, iteration).iteration);
}

OutcomeViewData outcome_data(const RunData& run, int trial, int iteration) {
  const TrialSamples& ts = trial_samples(run, trial, iteration);
  const auto task = task_for_run(run);
  OutcomeViewData d;
  d.points = ts.outcome;
  d.rewards = ts.reward;
  d.update = ts.update;
  for (const auto& s : task->outcome_spaces()) {
    if (s.name == run.outcome_space) d.describe(s);
  }
  d.title = run.label() + ": outcomes (" + run.outcome_space + "), iteration " + std::to_string(ts.iteration);
  return d;
}

}  // namespace es::ui
