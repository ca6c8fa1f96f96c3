#include "engine/sweep/sweep_preset.hpp"

#include <cmath>
#include <limits>
#include <set>

#include "engine/algorithms/algorithm_registry.hpp"
#include "engine/algorithms/policy_update.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/json_options.hpp"
#include "engine/core/limits.hpp"
#include "engine/learning/experiment_config.hpp"

namespace es {
namespace {

nlohmann::json plain(const nlohmann::ordered_json& j) {
  return nlohmann::json::parse(j.dump());
}

std::uint64_t saturating_mul(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a) return std::numeric_limits<std::uint64_t>::max();
  return a * b;
}

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) {
  return b > std::numeric_limits<std::uint64_t>::max() - a ? std::numeric_limits<std::uint64_t>::max() : a + b;
}

// Every key ExperimentConfig reads, less those an axis must not vary: the seed (the "seeds" axis
// does, so that seeds stay distinct within a setting) and the thread count (no result depends on it).
void check_axis_key(const std::string& key, const std::string& context) {
  if (key == "seed") throw InputError(context + ": 'seed' cannot be an axis: use \"seeds\" (a count or a list)");
  if (key == "threads") {
    throw InputError(context + ": 'threads' cannot be an axis: no result depends on it (sweep run --threads)");
  }
  if (key.rfind("task_options.", 0) == 0) {
    const std::string name = key.substr(13);
    if (name.empty() || name.front() == '.' || name.back() == '.' || name.find("..") != std::string::npos) {
      throw InputError(context + ": '" + key + "' must name a task option (task_options.NAME)");
    }
    return;
  }
  const nlohmann::json known = ExperimentConfig().to_json();
  if (known.contains(key)) return;
  std::string list;
  for (const auto& [k, v] : known.items()) {
    if (k != "seed" && k != "threads") list += (list.empty() ? "" : ", ") + k;
  }
  throw InputError(context + ": '" + key + "' is not a configuration key (known: " + list +
                   ", task_options.NAME, seeds)");
}

void check_distinct(const std::vector<nlohmann::json>& values, const std::string& context) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k) {
      if (values[i] == values[k]) throw InputError(context + " lists " + values[i].dump() + " twice");
    }
  }
}

SweepSeeds parse_seeds(const nlohmann::json& v, const std::string& context) {
  SweepSeeds s;
  if (v.is_number_integer()) {
    if (v.is_number_unsigned() && v.get<std::uint64_t>() >= 1 && v.get<std::uint64_t>() <= kMaxAxisValues) {
      s.count = v.get<std::size_t>();
      return s;
    }
    throw InputError(context + " must be a count from 1 to " + std::to_string(kMaxAxisValues) + " (got " + v.dump() +
                     ")");
  }
  if (!v.is_array()) throw InputError(context + " must be a count or a list of seeds");
  if (v.empty()) throw InputError(context + " is empty");
  if (v.size() > kMaxAxisValues) {
    throw InputError(context + " has " + std::to_string(v.size()) + " seeds, over the cap of " +
                     std::to_string(kMaxAxisValues) + " per axis");
  }
  s.listed = true;
  std::set<std::uint64_t> seen;
  for (const auto& x : v) {
    if (!x.is_number_unsigned()) throw InputError(context + ": " + x.dump() + " is not a seed (0 .. 2^64-1)");
    if (!seen.insert(x.get<std::uint64_t>()).second) throw InputError(context + " lists " + x.dump() + " twice");
    s.list.push_back(x.get<std::uint64_t>());
  }
  s.count = s.list.size();
  return s;
}

}  // namespace

bool algorithm_uses_beta(const std::string& algorithm) {
  const AlgorithmEntry* a = algorithm_or_null(algorithm);
  return a && a->uses_beta;
}

std::vector<nlohmann::json> range_values(const nlohmann::json& range, const std::string& context) {
  OptionReader r(range, context);
  if (!r.has("from") || !r.has("to") || !r.has("count")) {
    throw InputError(context + ": a range needs \"from\", \"to\" and \"count\"");
  }
  const double from = r.number("from", 0), to = r.number("to", 0);
  const int count = r.integer("count", 0, 2, static_cast<int>(kMaxAxisValues));
  const std::string scale = r.string("scale", "log");
  r.finish();
  if (scale != "log" && scale != "linear") {
    throw InputError(context + ": 'scale' must be \"log\" or \"linear\" (got \"" + scale + "\")");
  }
  if (from == to)
    throw InputError(context + ": a range needs different ends (from = to = " + range["from"].dump() + ")");
  std::vector<nlohmann::json> values;
  if (scale == "log") {
    if (!(from > 0) || !(to > 0)) {
      throw InputError(context + ": a log-spaced range needs positive ends (got from = " + range["from"].dump() +
                       ", to = " + range["to"].dump() + ")");
    }
    // Steps in log10, so that decades (10, 100, 1000) come out exact.
    const double a = std::log10(from), b = std::log10(to);
    for (int i = 0; i < count; ++i) {
      values.emplace_back(i == 0 ? from : i == count - 1 ? to : std::pow(10.0, a + (b - a) * i / (count - 1)));
    }
  } else {
    for (int i = 0; i < count; ++i) {
      values.emplace_back(i == count - 1 ? to : from + (to - from) * i / (count - 1));
    }
  }
  return values;
}

SweepPreset SweepPreset::parse(const nlohmann::ordered_json& j, const std::string& path) {
  const std::string context = "sweep preset '" + path + "'";
  if (!j.is_object()) throw InputError(context + " must be a JSON object");
  SweepPreset p;
  p.path = path;
  for (const auto& [key, value] : j.items()) {
    if (key != "title" && key != "note" && key != "base" && key != "axes") {
      throw InputError(context + ": '" + key + "' is not a sweep preset key (known: title, note, base, axes)");
    }
    if ((key == "title" || key == "note") && !value.is_string()) {
      throw InputError(context + ": '" + key + "' must be a string");
    }
  }
  p.title = j.value("title", "");
  p.note = j.value("note", "");
  if (j.contains("base")) {
    if (!j["base"].is_object()) throw InputError(context + ": 'base' must be a configuration object");
    p.base = plain(j["base"]);
    p.base.erase("threads");  // a machine's choice (sweep run --threads), not part of any point
  }
  if (!j.contains("axes") || !j["axes"].is_object()) {
    throw InputError(context + ": 'axes' must be an object of axes ({\"beta\": [100, 1000], \"seeds\": 5})");
  }
  for (const auto& [key, value] : j["axes"].items()) {
    const std::string axis_context = context + ": axis '" + key + "'";
    if (key == "seeds") {
      p.seeds = parse_seeds(plain(value), axis_context);
      continue;
    }
    check_axis_key(key, context);
    SweepAxis axis{key, {}};
    if (value.is_object()) {
      axis.values = range_values(plain(value), axis_context);
    } else if (value.is_array()) {
      for (const auto& v : value) axis.values.push_back(plain(v));
    } else {
      throw InputError(axis_context + " must be a list of values or a range ({\"from\", \"to\", \"count\"})");
    }
    if (axis.values.empty()) throw InputError(axis_context + " is empty");
    if (axis.values.size() > kMaxAxisValues) {
      throw InputError(axis_context + " has " + std::to_string(axis.values.size()) + " values, over the cap of " +
                       std::to_string(kMaxAxisValues) + " per axis");
    }
    check_distinct(axis.values, axis_context);
    if (key == "algorithm") {
      for (const auto& v : axis.values) {
        if (!v.is_string()) throw InputError(axis_context + ": " + v.dump() + " is not an algorithm name");
        try {
          make_policy_update(v.get<std::string>());
        } catch (const InputError& e) {
          throw InputError(axis_context + ": " + e.what());
        }
      }
    }
    p.axes.push_back(std::move(axis));
  }
  const std::uint64_t n = p.point_count();
  if (n > kMaxSweepPoints) {
    throw InputError(
        context + " has " + (n == std::numeric_limits<std::uint64_t>::max() ? "more than 2^64" : std::to_string(n)) +
        " points, over the cap of " + std::to_string(kMaxSweepPoints) + " per sweep: split it into several sweeps");
  }
  return p;
}

SweepPreset SweepPreset::load(const std::string& path) {
  const std::string text = read_file(path, limits::kMaxPresetBytes);
  nlohmann::ordered_json j;  // ordered: the axes vary in the preset's order
  try {
    j = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::ordered_json::out_of_range& e) {
    // 1e999 and integers beyond 64 bits are out of range, not parse errors (as load_json_file).
    throw InputError("'" + path + "' holds a number out of range: " + e.what());
  } catch (const nlohmann::ordered_json::exception& e) {
    throw InputError("'" + path + "' is not valid JSON: " + e.what());
  }
  return parse(j, path);
}

int SweepPreset::axis_index(const std::string& key) const {
  for (std::size_t i = 0; i < axes.size(); ++i) {
    if (axes[i].key == key) return static_cast<int>(i);
  }
  return -1;
}

std::string SweepPreset::base_algorithm() const {
  if (const auto it = base.find("algorithm"); it != base.end() && it->is_string()) return it->get<std::string>();
  std::string task = "reacher";
  if (const auto it = base.find("task"); it != base.end() && it->is_string()) task = it->get<std::string>();
  return ExperimentConfig::for_task(task).algorithm;
}

std::uint64_t SweepPreset::point_count() const {
  std::uint64_t others = 1, beta_values = 1;
  std::vector<std::string> algorithms;
  for (const auto& axis : axes) {
    if (axis.key == "beta") {
      beta_values = axis.values.size();
    } else if (axis.key == "algorithm") {
      for (const auto& v : axis.values) algorithms.push_back(v.get<std::string>());
    } else {
      others = saturating_mul(others, axis.values.size());
    }
  }
  if (algorithms.empty()) algorithms.push_back(base_algorithm());
  std::uint64_t per_other = 0;
  for (const auto& a : algorithms) per_other = saturating_add(per_other, algorithm_uses_beta(a) ? beta_values : 1);
  return saturating_mul(saturating_mul(others, per_other), seeds.size());
}

}  // namespace es
