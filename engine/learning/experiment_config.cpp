#include "engine/learning/experiment_config.hpp"

#include <cmath>

#include "engine/algorithms/algorithm_registry.hpp"
#include "engine/algorithms/policy_update.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/json_options.hpp"
#include "engine/core/limits.hpp"
#include "engine/tasks/task_registry.hpp"

namespace es {

ExperimentConfig::ExperimentConfig() : ExperimentConfig(for_task("reacher")) {}

ExperimentConfig ExperimentConfig::for_task(const std::string& name) {
  const TaskEntry& entry = find_task(name);
  ExperimentConfig c{Bare{}};
  c.task = entry.name;
  c.apply(entry.experiment_defaults, "the paper's settings for task '" + entry.name + "'");
  c.outcome.clear();  // "the task's default": stays right when only `task` is changed afterwards
  return c;
}

void ExperimentConfig::apply(const nlohmann::json& j, const std::string& context) {
  using namespace limits;
  OptionReader r(j, context);
  task = r.string("task", task);
  if (const auto* t = r.raw("task_options")) {
    if (!t->is_object()) r.fail("task_options", "must be a JSON object");
    task_options = *t;
  }
  algorithm = r.string("algorithm", algorithm);
  outcome = r.string("outcome", outcome);
  iterations = r.integer("iterations", iterations, 1, kMaxIterations);
  samples = r.integer("samples", samples, kMinSamples, kMaxSamples);
  trials = r.integer("trials", trials, 1, kMaxTrials);
  seed = r.unsigned64("seed", seed);
  threads = r.integer("threads", threads, 1, kMaxThreads);
  update.epsilon = r.positive("epsilon", update.epsilon);
  if (update.epsilon > kMaxEpsilon)
    r.fail("epsilon", "must be at most " + format_number(kMaxEpsilon) + " (got " + format_number(update.epsilon) + ")");
  update.beta = r.in_range("beta", update.beta, 0, kMaxBeta);
  update.wml_regularization = parse_wml_regularization(
      r.string("wml_regularization", name_of(update.wml_regularization)), context + ": wml_regularization");
  update.variance_floor = r.in_range("variance_floor", update.variance_floor, 0, 1);
  update.features = r.integer("features", update.features, 1, kMaxFeatures);
  update.cells_2d = r.integer("cells_2d", update.cells_2d, kMinCells2d, kMaxCells2d);
  update.cells_1d = r.integer("cells_1d", update.cells_1d, kMinCells1d, kMaxCells1d);
  update.integration_domain = parse_integration_domain(
      r.string("integration_domain", name_of(update.integration_domain)), context + ": integration_domain");
  update.domain_margin = r.in_range("domain_margin", update.domain_margin, 0, kMaxDomainMargin);
  update.more_pool = r.integer("more_pool", update.more_pool, 2, kMaxMorePool);
  update.more_gamma = r.number("more_gamma", update.more_gamma);
  update.more_h0 = r.in_range("more_h0", update.more_h0, -kMaxMoreH0, kMaxMoreH0);
  update.more_model = r.string("more_model", update.more_model);
  update.more_model_dim = r.integer("more_model_dim", update.more_model_dim, 0, kMaxMoreParameterDim);
  update.more_ridge = r.in_range("more_ridge", update.more_ridge, 0, kMaxMoreRidge);
  r.finish();
}

ExperimentConfig ExperimentConfig::from_json(const nlohmann::json& j, const std::string& context) {
  if (!j.is_object()) throw InputError(context + " must be a JSON object");
  std::string name = "reacher";
  if (const auto it = j.find("task"); it != j.end() && !it->is_null()) {
    if (!it->is_string()) throw InputError(context + ": 'task' must be a string");
    name = it->get<std::string>();
  }
  ExperimentConfig c = for_task(name);
  c.apply(j, context);
  try {
    c.validate();
    // The task options and the outcome space too, before any work: building the task checks
    // every option's range (a few milliseconds).
    const auto task = make_task(c.task, c.task_options);
    task->outcome_index(c.outcome_space());
    check_algorithm_fits(c.algorithm, *task);
  } catch (const InputError& e) {
    throw InputError(context + ": " + e.what());
  }
  return c;
}

void check_algorithm_fits(const std::string& algorithm, const Task& task) {
  const AlgorithmEntry& a = find_algorithm(algorithm);
  if (task.parameter_dim() > a.max_parameter_dim) {
    throw InputError(a.label + " fits a model of the " + std::to_string(task.parameter_dim()) +
                     " policy parameters, more than its limit of " + std::to_string(a.max_parameter_dim) +
                     " (its model would not fit in memory): use fewer links or basis functions, or another algorithm");
  }
}

std::string ExperimentConfig::outcome_space() const {
  return outcome.empty() ? find_task(task).default_outcome() : outcome;
}

void ExperimentConfig::validate() const {
  using namespace limits;
  find_task(task);
  make_policy_update(algorithm);
  auto bad = [](const std::string& what) { throw InputError(what); };
  auto in = [&](const char* key, double x, double lo, double hi) {
    if (!(x >= lo && x <= hi)) {
      bad(std::string(key) + " must be in [" + format_number(lo) + ", " + format_number(hi) + "] (got " +
          format_number(x) + ")");
    }
  };
  // The same ranges as apply() reads with, for configurations changed in code (the app, tests).
  in("iterations", iterations, 1, kMaxIterations);
  in("samples", samples, kMinSamples, kMaxSamples);
  in("trials", trials, 1, kMaxTrials);
  in("threads", threads, 1, kMaxThreads);
  if (!std::isfinite(update.epsilon) || !(update.epsilon > 0) || update.epsilon > kMaxEpsilon)
    bad("epsilon must be a positive number, at most " + format_number(kMaxEpsilon) + " (got " +
        format_number(update.epsilon) + ")");
  // The sample weights' KL to the uniform distribution is at most log N (all weight on one
  // sample): a bound at or beyond it does not bind and the weighted ML estimate degenerates.
  const AlgorithmEntry* a = algorithm_or_null(algorithm);
  if (a && a->kl_bounded_weights && update.epsilon >= std::log(static_cast<double>(samples))) {
    bad("epsilon (" + format_number(update.epsilon) +
        ") must be below log(samples) = " + format_number(std::log(static_cast<double>(samples))) +
        ": beyond it the KL bound cannot bind and the " + algorithm + " weights go to a single sample");
  }
  in("beta", update.beta, 0, kMaxBeta);
  in("features", update.features, 1, kMaxFeatures);
  in("cells_2d", update.cells_2d, kMinCells2d, kMaxCells2d);
  in("cells_1d", update.cells_1d, kMinCells1d, kMaxCells1d);
  in("domain_margin", update.domain_margin, 0, kMaxDomainMargin);
  in("more_pool", update.more_pool, 2, kMaxMorePool);
  in("more_h0", update.more_h0, -kMaxMoreH0, kMaxMoreH0);
  in("more_ridge", update.more_ridge, 0, kMaxMoreRidge);
  in("more_model_dim", update.more_model_dim, 0, kMaxMoreParameterDim);
  if (!std::isfinite(update.variance_floor) || update.variance_floor < 0 || update.variance_floor >= 1)
    bad("variance_floor must be in [0, 1) (got " + std::to_string(update.variance_floor) + ")");
  if (!(update.more_gamma > 0 && update.more_gamma <= 1))
    bad("more_gamma must be in (0, 1] (got " + format_number(update.more_gamma) + ")");
  if (update.more_model != "subspace" && update.more_model != "full")
    bad("more_model must be \"subspace\" or \"full\" (got \"" + update.more_model + "\")");
}

nlohmann::json ExperimentConfig::to_json() const {
  return {{"task", task},
          {"task_options", task_options},
          {"algorithm", algorithm},
          {"outcome", outcome},
          {"iterations", iterations},
          {"samples", samples},
          {"trials", trials},
          {"seed", seed},
          {"threads", threads},
          {"epsilon", update.epsilon},
          {"beta", update.beta},
          {"wml_regularization", name_of(update.wml_regularization)},
          {"variance_floor", update.variance_floor},
          {"features", update.features},
          {"cells_2d", update.cells_2d},
          {"cells_1d", update.cells_1d},
          {"integration_domain", name_of(update.integration_domain)},
          {"domain_margin", update.domain_margin},
          {"more_pool", update.more_pool},
          {"more_gamma", update.more_gamma},
          {"more_h0", update.more_h0},
          {"more_model", update.more_model},
          {"more_model_dim", update.more_model_dim},
          {"more_ridge", update.more_ridge}};
}

nlohmann::json overlay_config(const nlohmann::json& base, const nlohmann::json& over) {
  nlohmann::json out = base.is_object() ? base : nlohmann::json::object();
  if (!over.is_object()) return out;
  const auto task_of = [](const nlohmann::json& j) {
    const auto it = j.find("task");
    return it != j.end() && it->is_string() ? it->get<std::string>() : std::string("reacher");
  };
  if (over.contains("task") && task_of(over) != task_of(out)) {
    out.erase("task_options");
    out.erase("outcome");
  }
  for (const auto& [key, value] : over.items()) out[key] = value;
  return out;
}

nlohmann::json load_json_file(const std::string& path, std::uintmax_t max_bytes) {
  const std::string text = read_file(path, max_bytes);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::out_of_range& e) {
    // 1e999 and integers beyond 64 bits are out of range, not parse errors, in nlohmann::json.
    throw InputError("'" + path + "' holds a number out of range: " + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw InputError("'" + path + "' is not valid JSON: " + e.what());
  }
}

}  // namespace es
