#pragma once
// Turns a run directory into view data: the task is rebuilt from summary.json's config and the
// samples of an iteration the run kept are simulated again with traces (the run stores parameters, not
// trajectories). Throws es::InputError for a trial that does not exist or a view that does not
// fit the run's task.
#include <memory>
#include <string>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/core/thread_pool.hpp"
#include "engine/tasks/task.hpp"
#include "ui/data/run_data.hpp"
#include "ui/views/outcome_view.hpp"

namespace es::ui {

std::unique_ptr<Task> task_for_run(const RunData& run);
// The samples of `trial` at `iteration` (-1: the last); InputError listing the kept iterations
// for one the run did not record.
const TrialSamples& trial_samples(const RunData& run, int trial, int iteration = -1);
// The seed the learner gave sample i of `iteration` in `trial` (engine/learning/learner.cpp:
// mix_seed(mix_seed(mix_seed(seed, trial), iteration), i)), so noisy tasks replay exactly.
std::uint64_t rollout_seed(const RunData& run, int trial, int iteration, int sample);

OutcomeViewData outcome_data(const RunData& run, int trial, int iteration = -1);

// Threads simulate_traces uses for n rollouts: the machine's cores, at most n.
std::size_t trace_threads(std::size_t n);
// The pool simulate_traces runs on: trace_threads(n) threads, or the calling thread alone where the
// system refuses a worker (a process at its thread limit still gets its pictures, only slower).
std::unique_ptr<ThreadPool> trace_pool(std::size_t n, const ThreadFactory& factory = {});

// The samples of `trial` at `iteration` simulated again, as traces of the run's task's type
// (each task's pictures in ui/scenes/ ask for their own), on every core (each rollout its own
// seed and slot: the same traces on any number of threads); InputError when the run's task gives
// another kind of trace (the `view` does not fit it).
template <class Trace>
std::vector<Trace> simulate_traces(const RunData& run, int trial, int iteration, const std::string& view) {
  const TrialSamples& ts = trial_samples(run, trial, iteration);
  const auto task = task_for_run(run);
  const auto n = static_cast<std::size_t>(ts.theta.rows());
  std::vector<Trace> traces(n);
  const auto pool = trace_pool(n);
  pool->parallel_for(n, [&](std::size_t i) {
    const auto row = static_cast<Eigen::Index>(i);
    const Rollout r = task->rollout(ts.theta.row(row).transpose(),
                                    rollout_seed(run, ts.trial, ts.iteration, static_cast<int>(i)), true);
    const Trace* t = trace_as<Trace>(r);
    if (!t) throw InputError("the " + view + " view does not fit task '" + run.task + "'");
    traces[i] = *t;
  });
  return traces;
}

// "LABEL: CAPTION, iteration N": the title of a scene of `trial` at `iteration` (-1: the last).
std::string run_scene_title(const RunData& run, int trial, int iteration, const std::string& caption);

// A task's scene data (ReacherSceneData, ...) from a run: simulate_traces' traces and that title.
template <class SceneData, class Trace>
SceneData run_scene(const RunData& run, int trial, int iteration, const std::string& view, const std::string& caption) {
  SceneData d;
  d.samples = simulate_traces<Trace>(run, trial, iteration, view);
  d.title = run_scene_title(run, trial, iteration, caption);
  return d;
}

}  // namespace es::ui
