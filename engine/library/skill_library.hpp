#pragma once
// A library of skills (the paper's future work, Sec. V): what a learner found, kept so that a
// higher-level policy can later pick a skill by the outcome it produces. Built from a run
// directory (`empowered library build`) or from the live learner (the app): the final search
// distribution, and the samples of the last iterations with their parameters, outcomes (in the
// outcome space the learner used) and rewards.
//
// File (LIB.json): {"format": "empowered-skill-library", "version": 1, "task", "task_options",
// "outcome_space", "algorithm", "beta", "source", "policy": {"mean", "cov"},
// "skills": {"theta": N x D, "outcome": N x d, "reward": N, "iteration": N}}.
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/core/types.hpp"
#include "engine/policy/gaussian.hpp"
#include "engine/tasks/task.hpp"

namespace es {

inline constexpr const char* kSkillLibraryFormat = "empowered-skill-library";
inline constexpr int kSkillLibraryVersion = 1;

struct SkillLibrary {
  std::string task;  // registry name
  nlohmann::json task_options;
  std::string outcome_space;
  std::string algorithm;
  double beta = 0;     // in the paper's units, as typed
  std::string source;  // the run directory, or "live learner"
  Gaussian policy;     // the final search distribution
  Mat theta;           // N x D, one skill per row
  Mat outcome;         // N x d, in outcome_space
  Vec reward;          // N, as the learner measured it
  std::vector<int> iteration;

  Eigen::Index size() const { return theta.rows(); }
  // The task the library's skills run on, built from its options.
  std::unique_ptr<Task> make_task() const;
};

// Checks sizes, finiteness, the task and its outcome space, and that there is at least one skill;
// throws InputError naming the problem.
void validate_library(const SkillLibrary& library, const std::string& what);
nlohmann::json library_to_json(const SkillLibrary& library);
// Strict reader: the format tag and version, every key known, sizes and values checked.
SkillLibrary library_from_json(const nlohmann::json& j, const std::string& what);
SkillLibrary read_library(const std::filesystem::path& path);
void write_library(const std::filesystem::path& path, const SkillLibrary& library);

}  // namespace es
