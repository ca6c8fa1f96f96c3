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

namespace {

template <class E, std::size_t N>
const char* name_in(const std::pair<E, const char*> (&table)[N], E value) {
  for (const auto& [e, n] : table) {
    if (e == value) return n;
  }
  return "?";
}

template <class E, std::size_t N>
E parse_in(const std::pair<E, const char*> (&table)[N], const std::string& name, const std::string& key) {
  std::string valid;
  for (const auto& [e, n] : table) {
    if (name == n) return e;
    valid += (valid.empty() ? "\"" : ", \"") + std::string(n) + "\"";
  }
  throw InputError(key + " must be one of " + valid + " (got \"" + name + "\")");
}

constexpr std::pair<WmlRegularization, const char*> kWmlRegularizations[] = {
    {WmlRegularization::kNone, "none"},
    {WmlRegularization::kKlProjection, "kl-projection"},
    {WmlRegularization::kContractionBound, "contraction-bound"}};
constexpr std::pair<IntegrationDomain, const char*> kIntegrationDomains[] = {
    {IntegrationDomain::kFixed, "fixed"}, {IntegrationDomain::kAdaptive, "adaptive"}};

}  // namespace

const char* name_of(WmlRegularization r) {
  return name_in(kWmlRegularizations, r);
}
const char* name_of(IntegrationDomain d) {
  return name_in(kIntegrationDomains, d);
}
WmlRegularization parse_wml_regularization(const std::string& name, const std::string& key) {
  return parse_in(kWmlRegularizations, name, key);
}
IntegrationDomain parse_integration_domain(const std::string& name, const std::string& key) {
  return parse_in(kIntegrationDomains, name, key);
}

std::unique_ptr<PolicyUpdate> make_policy_update(const std::string& name) {
  return find_algorithm(name).make();
}

}  // namespace es
