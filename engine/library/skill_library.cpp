#include "engine/library/skill_library.hpp"

#include "engine/core/atomic_file.hpp"
#include "engine/core/json_options.hpp"
#include "engine/core/limits.hpp"
#include "engine/learning/experiment_config.hpp"
#include "engine/tasks/task_registry.hpp"

namespace es {

std::unique_ptr<Task> SkillLibrary::make_task() const {
  return es::make_task(task, task_options);
}

void validate_library(const SkillLibrary& l, const std::string& what) {
  const std::unique_ptr<Task> task = l.make_task();
  const auto& space = task->outcome_spaces()[static_cast<std::size_t>(task->outcome_index(l.outcome_space))];
  if (space.finite) {
    throw InputError(what + ": outcome space '" + l.outcome_space +
                     "' is finite; a skill library picks skills by a continuous outcome");
  }
  const Eigen::Index D = task->parameter_dim(), N = l.theta.rows();
  if (N == 0) throw InputError(what + " holds no skills");
  if (N > limits::kMaxLibrarySkills) {
    throw InputError(what + " holds " + std::to_string(N) + " skills; at most " +
                     std::to_string(limits::kMaxLibrarySkills) + " are read");
  }
  if (l.theta.cols() != D) {
    throw InputError(what + ": skills have " + std::to_string(l.theta.cols()) + " parameters, task '" + l.task +
                     "' has " + std::to_string(D));
  }
  if (l.outcome.rows() != N || l.outcome.cols() != space.dim || l.reward.size() != N ||
      static_cast<Eigen::Index>(l.iteration.size()) != N) {
    throw InputError(what + ": theta, outcome, reward and iteration must have one row per skill (" + std::to_string(N) +
                     "), outcomes " + std::to_string(space.dim) + " columns");
  }
  if (!l.theta.allFinite() || !l.outcome.allFinite() || !l.reward.allFinite()) {
    throw InputError(what + " holds a non-finite parameter, outcome or reward");
  }
  if (l.policy.dim() != D) throw InputError(what + ": the policy has the wrong dimension");
}

nlohmann::json library_to_json(const SkillLibrary& l) {
  return {{"format", kSkillLibraryFormat},
          {"version", kSkillLibraryVersion},
          {"task", l.task},
          {"task_options", l.task_options},
          {"outcome_space", l.outcome_space},
          {"algorithm", l.algorithm},
          {"beta", l.beta},
          {"source", l.source},
          {"policy", {{"mean", to_json(l.policy.mean())}, {"cov", to_json(l.policy.cov())}}},
          {"skills",
           {{"theta", to_json(l.theta)},
            {"outcome", to_json(l.outcome)},
            {"reward", to_json(l.reward)},
            {"iteration", l.iteration}}}};
}

SkillLibrary library_from_json(const nlohmann::json& j, const std::string& what) {
  if (!j.is_object() || !j.contains("format") || j["format"] != kSkillLibraryFormat) {
    throw InputError(what + " is not a skill library (no \"format\": \"" + kSkillLibraryFormat +
                     "\"); `empowered library build` writes one");
  }
  OptionReader r(j, what);
  r.string("format", "");
  const int version = r.integer("version", 0, 0);
  if (version != kSkillLibraryVersion) {
    throw InputError(what + " is a version " + std::to_string(version) + " skill library; this build reads version " +
                     std::to_string(kSkillLibraryVersion));
  }
  SkillLibrary l;
  l.task = r.string("task", "");
  if (l.task.empty()) throw InputError(what + ": \"task\" is missing");
  const nlohmann::json* options = r.raw("task_options");
  l.task_options = options ? *options : nlohmann::json::object();
  l.outcome_space = r.string("outcome_space", "");
  l.algorithm = r.string("algorithm", "");
  l.beta = r.non_negative("beta", 0.0);
  l.source = r.string("source", "");
  const std::unique_ptr<Task> task = l.make_task();  // validates the options
  const Eigen::Index D = task->parameter_dim();
  if (task->outcome_spaces()[static_cast<std::size_t>(task->outcome_index(l.outcome_space))].finite) {
    throw InputError(what + ": outcome space '" + l.outcome_space +
                     "' is finite; a skill library picks skills by a continuous outcome");
  }
  {
    const nlohmann::json& p = r.required("policy");
    OptionReader pr(p, what + ".policy");
    const Vec mean = finite_vector(pr.required("mean"), what + ".policy.mean", D);
    const Mat cov = finite_matrix(pr.required("cov"), what + ".policy.cov", D, D);
    pr.finish();
    auto g = Gaussian::make_repaired(mean, cov);
    if (!g) throw InputError(what + ".policy.cov is not a covariance");
    l.policy = *g;
  }
  {
    const nlohmann::json& s = r.required("skills");
    OptionReader sr(s, what + ".skills");
    const nlohmann::json& theta = sr.required("theta");
    if (theta.is_array() && theta.size() > static_cast<std::size_t>(limits::kMaxLibrarySkills)) {
      throw InputError(what + " holds " + std::to_string(theta.size()) + " skills; at most " +
                       std::to_string(limits::kMaxLibrarySkills) + " are read");
    }
    l.theta = finite_matrix(theta, what + ".skills.theta", -1, D);
    const Eigen::Index N = l.theta.rows();
    const int d = task->outcome_spaces()[static_cast<std::size_t>(task->outcome_index(l.outcome_space))].dim;
    l.outcome = finite_matrix(sr.required("outcome"), what + ".skills.outcome", N, d);
    l.reward = finite_vector(sr.required("reward"), what + ".skills.reward", N);
    const nlohmann::json& it = sr.required("iteration");
    if (!it.is_array() || static_cast<Eigen::Index>(it.size()) != N) {
      throw InputError(what + ".skills.iteration must be an array of " + std::to_string(N) + " integers");
    }
    for (const auto& x : it) {
      if (!x.is_number_integer() || x.get<long long>() < 0 || x.get<long long>() > limits::kMaxIterations) {
        throw InputError(what + ".skills.iteration holds something other than an iteration number");
      }
      l.iteration.push_back(x.get<int>());
    }
    sr.finish();
  }
  r.finish();
  validate_library(l, what);
  return l;
}

SkillLibrary read_library(const std::filesystem::path& path) {
  const std::string what = "skill library '" + path.string() + "'";
  return library_from_json(load_json_file(path.string(), limits::kMaxRunFileBytes), what);
}

void write_library(const std::filesystem::path& path, const SkillLibrary& library) {
  validate_library(library, "the skill library");
  write_file_atomically(path, library_to_json(library).dump(1) + "\n");
}

}  // namespace es
