#include "engine/outcomes/outcome_density.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <type_traits>

#include "engine/core/error.hpp"
#include "engine/core/json_options.hpp"

namespace es {

namespace {

// The JSON object a path "a.b" names in `j` (created when writing).
nlohmann::json& at_path(nlohmann::json& j, const std::string& path, std::string& leaf) {
  const auto dot = path.find('.');
  if (dot == std::string::npos) {
    leaf = path;
    return j;
  }
  leaf = path.substr(dot + 1);
  return j[path.substr(0, dot)];
}

const nlohmann::json& at_path(const nlohmann::json& j, const std::string& path, const std::string& what,
                              std::string& leaf) {
  const auto dot = path.find('.');
  if (dot == std::string::npos) {
    leaf = path;
    return j;
  }
  leaf = path.substr(dot + 1);
  const std::string parent = path.substr(0, dot);
  if (!j.contains(parent) || !j[parent].is_object()) throw InputError(what + "." + parent + " must be a JSON object");
  return j[parent];
}

}  // namespace

nlohmann::json to_json(const OutcomeDensity& d) {
  nlohmann::json j = {{"algorithm", d.algorithm}};
  OutcomeDensity::for_each_field(d, [&](const char* path, const char*, const auto& value) {
    std::string leaf;
    nlohmann::json& parent = at_path(j, path, leaf);
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, double>) {
      parent[leaf] = value;
    } else {
      parent[leaf] = to_json(value);
    }
  });
  j["domain"]["cells"] = d.cells;
  return j;
}

OutcomeDensity outcome_density_from_json(const nlohmann::json& j, const std::string& what, Eigen::Index dim) {
  if (!j.is_object()) throw InputError(what + " must be a JSON object");
  OutcomeDensity d;
  d.algorithm = j.value("algorithm", std::string());
  OutcomeDensity::for_each_field(d, [&](const char* path, const char*, auto& value) {
    std::string leaf;
    const nlohmann::json& parent = at_path(j, path, what, leaf);
    const std::string name = what + "." + path;
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, double>) {
      // Files from before beta and eta were written read as 0.
      const nlohmann::json x = parent.value(leaf, nlohmann::json(0.0));
      if (!x.is_number() || !std::isfinite(x.get<double>())) throw InputError(name + " must be a finite number");
      value = x.get<double>();
    } else {
      if (!parent.contains(leaf)) throw InputError(what + " has no \"" + path + "\"");
      if constexpr (std::is_same_v<T, Mat>) {
        value = finite_matrix(parent[leaf], name);
      } else {
        value = finite_vector(parent[leaf], name);
      }
    }
  });
  if (j.contains("domain") && j["domain"].contains("cells") && j["domain"]["cells"].is_number_integer()) {
    d.cells = j["domain"]["cells"].get<int>();
  }
  const Eigen::Index K = d.centers.rows();
  if (K > 0 && d.centers.cols() != dim) {
    throw InputError(what + ".centers has " + std::to_string(d.centers.cols()) + " columns for " + std::to_string(dim) +
                     "-dimensional outcomes");
  }
  if (d.bandwidths.size() != K) {
    throw InputError(what + ".bandwidths must have " + std::to_string(K) + " entries (got " +
                     std::to_string(d.bandwidths.size()) + ")");
  }
  if (K > 0 && !(d.bandwidths.array() > 0).all()) throw InputError(what + ".bandwidths must be positive");
  if (K > 0 && d.mu.size() != K) {
    throw InputError(what + ".mu must have " + std::to_string(K) + " entries (got " + std::to_string(d.mu.size()) +
                     ")");
  }
  if (d.domain_hi.size() != d.domain_lo.size()) {
    throw InputError(what + ".domain.hi must have " + std::to_string(d.domain_lo.size()) + " entries (got " +
                     std::to_string(d.domain_hi.size()) + ")");
  }
  if (d.domain_lo.size() != 0 && d.domain_lo.size() != dim) {
    throw InputError(what + ".domain has " + std::to_string(d.domain_lo.size()) + " coordinates for " +
                     std::to_string(dim) + "-dimensional outcomes");
  }
  return d;
}

bool first_non_finite_field(const OutcomeDensity& d, std::string& what, double& bad) {
  bool found = false;
  OutcomeDensity::for_each_field(d, [&](const char*, const char* description, const auto& value) {
    if (found) return;
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, double>) {
      found = !std::isfinite(value);
      if (found) bad = value;
    } else {
      for (Eigen::Index i = 0; i < value.size() && !found; ++i) {
        found = !std::isfinite(value.data()[i]);
        if (found) bad = value.data()[i];
      }
    }
    if (found) what = description;
  });
  return found;
}

}  // namespace es
