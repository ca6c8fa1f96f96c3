#pragma once
// The algorithms, each describing itself (after the task registry): what the UI, the command line,
// sweeps and the checks of a configuration ask of an algorithm, so that none of them compares its
// name. Each entry is defined next to its update (reps_update.cpp, empowered_update.cpp,
// more_update.cpp) and listed once in algorithm_registry.cpp.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/algorithms/policy_update.hpp"

namespace es {

struct AlgorithmEntry {
  std::string name;         // as typed: flags, presets, sessions, run directories
  std::string label;        // for legends and tables, e.g. "Empowered Skills"
  std::string description;  // one line for help texts
  // Uses the outcome-entropy trade-off beta (the beta slider, a sweep's beta axis, "β = " in
  // labels). Algorithms without it are the references a sweep runs once per seed.
  bool uses_beta = false;
  // Weights its samples by a KL-bounded dual (REPS, Empowered Skills): the bound must stay below
  // log(samples), where the weights would go to one sample.
  bool kl_bounded_weights = true;
  // Keeps a pool of earlier iterations' samples (MORE): session files carry it.
  bool keeps_pool = false;
  // The paper's baseline, against which Table I states outcome areas ("220 times" REPS's).
  bool area_baseline = false;
  // Most policy parameters it can fit (MORE's quadratic model has 1 + D + D(D+1)/2 coefficients).
  int max_parameter_dim = 0;
  std::function<std::unique_ptr<PolicyUpdate>()> make;
};

AlgorithmEntry reps_algorithm();       // reps_update.cpp
AlgorithmEntry empowered_algorithm();  // empowered_update.cpp
AlgorithmEntry more_algorithm();       // more_update.cpp

const std::vector<AlgorithmEntry>& algorithm_registry();
// Throws InputError naming the algorithm and listing the valid ones.
const AlgorithmEntry& find_algorithm(const std::string& name);
// Null for an unknown name (callers that report it themselves).
const AlgorithmEntry* algorithm_or_null(const std::string& name);

}  // namespace es
