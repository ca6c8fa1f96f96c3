#include "engine/algorithms/algorithm_registry.hpp"

#include "engine/core/error.hpp"

namespace es {

const std::vector<AlgorithmEntry>& algorithm_registry() {
  static const std::vector<AlgorithmEntry> entries{reps_algorithm(), empowered_algorithm(), more_algorithm()};
  return entries;
}

const AlgorithmEntry* algorithm_or_null(const std::string& name) {
  for (const AlgorithmEntry& e : algorithm_registry()) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

const std::vector<std::string>& policy_update_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const AlgorithmEntry& e : algorithm_registry()) n.push_back(e.name);
    return n;
  }();
  return names;
}

const AlgorithmEntry& find_algorithm(const std::string& name) {
  if (const AlgorithmEntry* e = algorithm_or_null(name)) return *e;
  std::string valid;
  for (const auto& n : policy_update_names()) valid += (valid.empty() ? "" : ", ") + n;
  throw InputError("unknown algorithm '" + name + "' (valid: " + valid + ")");
}

std::unique_ptr<PolicyUpdate> make_policy_update(const std::string& name) {
  return find_algorithm(name).make();
}

}  // namespace es
