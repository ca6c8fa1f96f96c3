#include "ui/data/run_data.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "engine/algorithms/algorithm_registry.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/json_options.hpp"
#include "engine/core/limits.hpp"
#include "engine/learning/experiment.hpp"
#include "engine/learning/experiment_config.hpp"
#include "engine/tasks/task_registry.hpp"

namespace es::ui {
namespace fs = std::filesystem;
namespace {

// A run directory is read strictly: it is checked whole (every number finite and parsed to its
// last character, every size the configuration's) and its files against each other, so that a
// broken or mixed directory is refused with a message rather than drawn.

nlohmann::json parse_json(const fs::path& path) {
  try {
    return nlohmann::json::parse(read_file(path, limits::kMaxRunFileBytes));
  } catch (const nlohmann::json::exception& e) {
    throw InputError("malformed JSON in " + path.string() + ": " + e.what());
  }
}

double strict_number(std::string_view cell, const fs::path& path, std::size_t line) {
  double x = 0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), x);
  if (cell.empty() || ec != std::errc() || end != cell.data() + cell.size() || !std::isfinite(x)) {
    throw InputError("bad number '" + std::string(cell) + "' in " + path.string() + " line " + std::to_string(line) +
                     " (a finite decimal number expected)");
  }
  return x;
}

void read_curves(const fs::path& path, RunData& run, int trials, int iterations) {
  const std::string text = read_file(path, limits::kMaxRunFileBytes);
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw InputError(path.string() + " is empty");
  std::istringstream header(line);
  for (std::string col; std::getline(header, col, ',');) run.curve_columns.push_back(col);
  if (run.curve_columns != curves_columns()) {
    std::string expected;
    for (const auto& c : curves_columns()) expected += (expected.empty() ? "" : ",") + c;
    throw InputError(path.string() + " has the header '" + line + "', expected '" + expected + "'");
  }
  std::size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) throw InputError(path.string() + " has an empty line " + std::to_string(number));
    std::vector<double> row;
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = line.find(',', start);
      const std::string_view cell =
          std::string_view(line).substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      row.push_back(strict_number(cell, path, number));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (row.size() != run.curve_columns.size()) {
      throw InputError(path.string() + " line " + std::to_string(number) + " has " + std::to_string(row.size()) +
                       " values for " + std::to_string(run.curve_columns.size()) + " columns");
    }
    // One row per trial and iteration, trial after trial, iterations in order.
    const std::size_t k = run.curve_rows.size();
    const auto trial = static_cast<double>(k / static_cast<std::size_t>(iterations));
    const auto iteration = static_cast<double>(k % static_cast<std::size_t>(iterations));
    if (row[0] != trial || row[1] != iteration) {
      throw InputError(path.string() + " line " + std::to_string(number) + " is trial " + format_number(row[0]) +
                       ", iteration " + format_number(row[1]) + "; expected trial " + format_number(trial) +
                       ", iteration " + format_number(iteration));
    }
    run.curve_rows.push_back(std::move(row));
    if (run.curve_rows.size() > static_cast<std::size_t>(trials) * static_cast<std::size_t>(iterations)) break;
  }
  const std::size_t expected = static_cast<std::size_t>(trials) * static_cast<std::size_t>(iterations);
  if (run.curve_rows.size() != expected) {
    throw InputError(path.string() + " has " + std::to_string(run.curve_rows.size()) + " rows; summary.json's " +
                     std::to_string(trials) + " trials x " + std::to_string(iterations) + " iterations need " +
                     std::to_string(expected));
  }
}

bool close(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)) + 1e-12;
}

// summary.json's last-iteration means are those of curves.csv's last rows: a summary of one run
// beside the curves of another (a mixed directory) fails here.
void check_summary_against_curves(const nlohmann::json& summary, const RunData& run, int trials, int iterations,
                                  const fs::path& dir) {
  const nlohmann::json& last = summary.at("last_iteration");
  for (const char* key : {"policy_entropy", "outcome_entropy", "reward"}) {
    const nlohmann::json& entry = last.at(key);
    const double mean = entry.at("mean").get<double>();
    const double std = entry.at("std").get<double>();
    if (!std::isfinite(mean) || !std::isfinite(std)) {
      throw InputError("summary.json in " + dir.string() + ": last_iteration." + key + " is not finite");
    }
    const int col = run.column(std::string(key) == "reward" ? "reward_mean" : key);
    double sum = 0;
    for (int t = 0; t < trials; ++t) {
      sum += run.curve_rows[static_cast<std::size_t>(t) * static_cast<std::size_t>(iterations) +
                            static_cast<std::size_t>(iterations - 1)][static_cast<std::size_t>(col)];
    }
    const double curves_mean = sum / trials;
    if (!close(mean, curves_mean)) {
      throw InputError("summary.json and curves.csv in " + dir.string() + " disagree: last_iteration." + key +
                       ".mean is " + format_number(mean) + ", the mean of curves.csv's last rows " +
                       format_number(curves_mean) + " (files of different runs?)");
    }
  }
}

}  // namespace

std::string RunData::label() const {
  std::string s = algorithm;
  if (const AlgorithmEntry* a = algorithm_or_null(algorithm); a && a->uses_beta) {
    char buf[64];
    std::snprintf(buf, sizeof buf, ", \u03b2 = %g", beta);
    s += buf;
  }
  return s;
}

int RunData::column(const std::string& name) const {
  for (std::size_t i = 0; i < curve_columns.size(); ++i) {
    if (curve_columns[i] == name) return static_cast<int>(i);
  }
  return -1;
}

int RunData::last_iteration() const {
  return trials.empty() ? 0 : trials.front().iteration;
}

std::vector<int> RunData::sample_iterations(int trial) const {
  std::vector<int> out;
  for (const auto& r : recorded) {
    if (r.trial == trial) out.push_back(r.iteration);
  }
  if (out.empty() || out.back() != last_iteration()) out.push_back(last_iteration());
  return out;
}

namespace {

// One set of samples (theta, outcome, reward) of `N` samples, strictly: sizes, finite values, and
// the classes of a finite outcome space.
void read_sample_set(const nlohmann::json& t, const std::string& tw, TrialSamples& ts, const OutcomeSpace& space,
                     Eigen::Index N, Eigen::Index D, Eigen::Index d) {
  ts.theta = finite_matrix(t.at("theta"), tw + ".theta", N, D);
  ts.outcome = finite_matrix(t.at("outcome"), tw + ".outcome", N, d);
  ts.reward = finite_vector(t.at("reward"), tw + ".reward", N);
  if (space.finite) {
    for (Eigen::Index k = 0; k < N; ++k) {
      const double c = ts.outcome(k, 0);
      if (c != std::floor(c) || c < 0 || c >= space.classes()) {
        throw InputError(tw + ".outcome[" + std::to_string(k) + "] = " + format_number(c) + " is not a class of '" +
                         space.name + "'");
      }
    }
  }
}

}  // namespace

RunData load_run(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError("run directory " + dir.string() + " does not exist");
  RunData run;
  run.dir = dir;
  const nlohmann::json summary = parse_json(dir / "summary.json");
  const std::string summary_what = "summary.json in " + dir.string();
  if (!summary.is_object() || !summary.contains("config")) throw InputError(summary_what + " has no \"config\"");
  // The configuration as a run would take it: known keys, ranges, a task that builds.
  const ExperimentConfig config = ExperimentConfig::from_json(summary["config"], summary_what + ": config");
  std::shared_ptr<const Task> task;
  try {
    task = make_task(config.task, config.task_options);
  } catch (const InputError& e) {
    throw InputError(summary_what + ": config: " + e.what());
  }
  run.config = summary["config"];
  run.task = config.task;
  run.algorithm = config.algorithm;
  run.outcome_space = config.outcome_space();
  run.beta = config.update.beta;
  run.seed = config.seed;
  const OutcomeSpace& space = task->outcome_spaces()[static_cast<std::size_t>(task->outcome_index(run.outcome_space))];
  const Eigen::Index D = task->parameter_dim(), d = space.dim, N = config.samples;

  read_curves(dir / "curves.csv", run, config.trials, config.iterations);
  try {
    check_summary_against_curves(summary, run, config.trials, config.iterations, dir);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("unexpected " + summary_what + ": " + e.what());
  }

  const fs::path samples_path = dir / "samples.json";
  const nlohmann::json samples = parse_json(samples_path);
  const std::string what = samples_path.string();
  try {
    if (!samples.is_object()) throw InputError(what + " must be a JSON object");
    if (samples.value("outcome_space", run.outcome_space) != run.outcome_space) {
      throw InputError(what + " is for outcome space '" + samples["outcome_space"].get<std::string>() +
                       "', summary.json for '" + run.outcome_space + "'");
    }
    const nlohmann::json& trials = samples.at("trials");
    if (!trials.is_array() || trials.size() != static_cast<std::size_t>(config.trials)) {
      throw InputError(what + " holds " + std::to_string(trials.is_array() ? trials.size() : 0) +
                       " trials, summary.json " + std::to_string(config.trials));
    }
    const int reward_col = run.column("reward_mean");
    // curves.csv's reward_mean of one trial's iteration (rows by trial, then iteration).
    auto curves_reward_mean = [&](std::size_t trial, int iteration) {
      return run.curve_rows[trial * static_cast<std::size_t>(config.iterations) + static_cast<std::size_t>(iteration)]
                           [static_cast<std::size_t>(reward_col)];
    };
    for (std::size_t i = 0; i < trials.size(); ++i) {
      const nlohmann::json& t = trials[i];
      const std::string tw = what + ": trials[" + std::to_string(i) + "]";
      TrialSamples ts;
      auto index = [&](const char* key) {
        const nlohmann::json& v = t.at(key);
        if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > limits::kMaxIterations) {
          throw InputError(tw + ": '" + key + "' must be a small non-negative integer");
        }
        return static_cast<int>(v.get<long long>());
      };
      ts.trial = index("trial");
      ts.iteration = index("iteration");
      if (ts.trial != static_cast<int>(i) || ts.iteration != config.iterations - 1) {
        throw InputError(tw + " is trial " + std::to_string(ts.trial) + ", iteration " + std::to_string(ts.iteration) +
                         "; expected trial " + std::to_string(i) + ", iteration " +
                         std::to_string(config.iterations - 1) + " (the last)");
      }
      read_sample_set(t, tw, ts, space, N, D, d);
      if (t.contains("policy_mean")) ts.policy_mean = finite_vector(t["policy_mean"], tw + ".policy_mean", D);
      if (t.contains("policy_cov")) ts.policy_cov = finite_matrix(t["policy_cov"], tw + ".policy_cov", D, D);
      // The samples are those of curves.csv's last row of this trial.
      const double curves_reward = curves_reward_mean(i, config.iterations - 1);
      if (!close(ts.reward.mean(), curves_reward)) {
        throw InputError(tw + ": the samples' mean reward " + format_number(ts.reward.mean()) +
                         " is not curves.csv's last reward_mean " + format_number(curves_reward) +
                         " (files of different runs?)");
      }
      if (t.contains("last_update")) ts.update = outcome_density_from_json(t["last_update"], tw + ".last_update", d);
      // The samples of earlier iterations kept by `run --keep-last / --record-every` (absent in
      // run directories from before they were kept): each iteration once, in order, and each
      // set's rewards those of its row of curves.csv.
      if (t.contains("recorded")) {
        const nlohmann::json& rec = t["recorded"];
        if (!rec.is_array() || rec.size() > static_cast<std::size_t>(config.iterations)) {
          throw InputError(tw + ".recorded must be an array of at most " + std::to_string(config.iterations) +
                           " iterations");
        }
        int previous = -1;
        for (std::size_t k = 0; k < rec.size(); ++k) {
          const nlohmann::json& r = rec[k];
          const std::string rw = tw + ".recorded[" + std::to_string(k) + "]";
          if (!r.is_object()) throw InputError(rw + " must be a JSON object");
          TrialSamples rs;
          rs.trial = ts.trial;
          const nlohmann::json& it = r.at("iteration");
          if (!it.is_number_integer() || it.get<long long>() <= previous || it.get<long long>() >= config.iterations) {
            throw InputError(rw + ": 'iteration' must be an integer after " + std::to_string(previous) + " and below " +
                             std::to_string(config.iterations));
          }
          rs.iteration = static_cast<int>(it.get<long long>());
          previous = rs.iteration;
          read_sample_set(r, rw, rs, space, N, D, d);
          const double row_reward = curves_reward_mean(i, rs.iteration);
          if (!close(rs.reward.mean(), row_reward)) {
            throw InputError(rw + ": the samples' mean reward " + format_number(rs.reward.mean()) +
                             " is not curves.csv's reward_mean " + format_number(row_reward) + " of iteration " +
                             std::to_string(rs.iteration));
          }
          if (r.contains("update")) rs.update = outcome_density_from_json(r["update"], rw + ".update", d);
          run.recorded.push_back(std::move(rs));
        }
      }
      run.trials.push_back(std::move(ts));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError("unexpected " + what + ": " + e.what());
  }
  return run;
}

}  // namespace es::ui
