#include "app/commands/config_flags.hpp"

#include <cmath>

#include "engine/core/error.hpp"

namespace es::app {

void ConfigFlags::add_to(CLI::App& cmd) {
  cmd.add_option("--preset", preset, "JSON preset file (flags given here override it)");
  cmd.add_option("--task", task, "task: reacher | table-tennis");
  cmd.add_option("--algo", algo, "policy update: reps | empowered | more");
  cmd.add_option("--outcome", outcome, "outcome space (task-specific, e.g. middle-joint)");
  cmd.add_option("--beta", beta, "outcome-entropy trade-off beta (reward units)");
  cmd.add_option("--epsilon", epsilon, "KL bound epsilon");
  cmd.add_option("--iterations", iterations, "policy updates per trial");
  cmd.add_option("--samples", samples, "rollouts per iteration");
  cmd.add_option("--trials", trials, "independent trials");
  cmd.add_option("--seed", seed, "random seed");
  cmd.add_option("--threads", threads, "worker threads (results do not depend on it)");
}

ExperimentConfig ConfigFlags::resolve() const {
  ExperimentConfig c;
  if (!preset.empty()) c = ExperimentConfig::from_json(load_json_file(preset), "preset '" + preset + "'");
  nlohmann::json overrides = nlohmann::json::object();
  if (task) overrides["task"] = *task;
  if (algo) overrides["algorithm"] = *algo;
  if (outcome) overrides["outcome"] = *outcome;
  if (iterations) overrides["iterations"] = *iterations;
  if (samples) overrides["samples"] = *samples;
  if (trials) overrides["trials"] = *trials;
  if (threads) overrides["threads"] = *threads;
  if (seed) overrides["seed"] = *seed;
  // NaN cannot travel through JSON; check numbers given on the command line here.
  auto finite = [](const char* name, double v) {
    if (!std::isfinite(v)) throw InputError(std::string("--") + name + " must be a finite number");
  };
  if (beta) finite("beta", *beta), overrides["beta"] = *beta;
  if (epsilon) finite("epsilon", *epsilon), overrides["epsilon"] = *epsilon;
  if (task && !preset.empty()) c.task_options = nlohmann::json::object();
  c.apply_json(overrides, "command line");
  return c;
}

}  // namespace es::app
