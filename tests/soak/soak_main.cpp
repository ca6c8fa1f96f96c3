// Soak test (ctest label `soak`, outside the normal suite): one learner per task and algorithm at
// the task's defaults (the paper's experiment), stepped for thousands of iterations as a
// researcher's session would be, asserting that the run stays sound:
//   - no NaN or inf in policies, samples, rewards, outcomes or update reports;
//   - resident memory flat after the first 100 iterations (within --rss-tolerance-mib);
//   - no covariance repair after the first 50 iterations;
//   - the realised KL(pi_new || pi_old) of every update below 50 epsilon.
// Prints one Markdown row per run (the README's soak table) and optionally writes the per-update
// curve as CSV. Exit code 1 if any run misses the aim, 2 for bad input.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/learning/experiment_config.hpp"
#include "engine/learning/learner.hpp"
#include "engine/tasks/task_registry.hpp"

namespace es {
namespace {

// Resident set size of this process in KiB (Linux), 0 if unknown.
long resident_kib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return 0;
}

bool finite_report(const UpdateReport& r) {
  return std::isfinite(r.kl) && std::isfinite(r.wml_kl) && std::isfinite(r.eta) && std::isfinite(r.ess) &&
         std::isfinite(r.dual) && r.mu.allFinite() && r.weights.allFinite();
}

bool finite_iteration(const IterationResult& it) {
  if (!it.policy_after.mean().allFinite() || !it.policy_after.cov().allFinite()) return false;
  if (!it.theta.allFinite() || !it.rewards.allFinite() || !it.outcomes.allFinite()) return false;
  for (const Rollout& r : it.rollouts) {
    if (!std::isfinite(r.reward)) return false;
    for (const Vec& o : r.outcomes)
      if (!o.allFinite()) return false;
  }
  const IterationMetrics& m = it.metrics;
  return std::isfinite(m.policy_entropy) && std::isfinite(m.outcome_entropy) && std::isfinite(m.reward_mean) &&
         finite_report(it.report);
}

struct SoakLimits {
  int repair_grace = 50;  // iterations in which a covariance repair is tolerated
  int rss_after = 100;    // memory must be flat after this many iterations
  double rss_tolerance_mib = 8.0;
  double kl_factor = 50.0;  // every realised KL below kl_factor * epsilon
};

struct SoakResult {
  std::string task, algorithm, regularization;
  double epsilon = 0, beta = 0, variance_floor = 0;
  int iterations = 0;
  std::vector<double> kl;
  int repairs = 0, late_repairs = 0, first_late_repair = -1;
  int non_finite = 0, first_non_finite = -1;
  int invalid_samples = 0;
  int fallbacks = 0;
  long rss_at_limit_kib = 0, rss_end_kib = 0, rss_max_after_kib = 0;
  double final_policy_entropy = 0, final_reward = 0, final_outcome_entropy = 0;
  double seconds = 0;
  std::vector<std::string> failures;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

SoakResult soak(const ExperimentConfig& config, const SoakLimits& limits, const std::string& csv_path) {
  SoakResult res;
  res.task = config.task;
  res.algorithm = config.algorithm;
  res.regularization = name_of(config.update.wml_regularization);
  res.epsilon = config.update.epsilon;
  res.beta = config.update.beta;
  res.variance_floor = config.update.variance_floor;
  res.iterations = config.iterations;
  std::shared_ptr<const Task> task = make_task(config.task, config.task_options);
  Learner learner(task, config.algorithm, config.outcome_space(), config.samples, config.seed, 0);
  ThreadPool pool(static_cast<std::size_t>(config.threads));
  std::ofstream csv;
  if (!csv_path.empty()) {
    csv.open(csv_path);
    if (!csv) throw InputError("cannot write '" + csv_path + "'");
    csv << "iteration,kl,wml_kl,step,policy_entropy,outcome_entropy,reward_mean,ess,repaired,rss_kib\n";
  }
  // The curve is kept as `empowered run` keeps it, so that its memory is part of what is measured.
  std::vector<IterationMetrics> curve;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < config.iterations; ++i) {
    IterationResult it = learner.step(config.update, &pool, false);
    curve.push_back(it.metrics);
    bool repaired = false;
    for (const auto& w : it.report.warnings)
      if (w.find("repaired") != std::string::npos) repaired = true;
    if (repaired) {
      ++res.repairs;
      if (i >= limits.repair_grace) {
        ++res.late_repairs;
        if (res.first_late_repair < 0) res.first_late_repair = i;
      }
    }
    if (!finite_iteration(it)) {
      ++res.non_finite;
      if (res.first_non_finite < 0) res.first_non_finite = i;
    }
    res.invalid_samples += it.metrics.invalid_samples;
    if (it.report.fallback) ++res.fallbacks;
    res.kl.push_back(it.report.kl);
    const long rss = resident_kib();
    if (i + 1 == limits.rss_after) res.rss_at_limit_kib = rss;
    if (i + 1 > limits.rss_after) res.rss_max_after_kib = std::max(res.rss_max_after_kib, rss);
    res.rss_end_kib = rss;
    if (csv) {
      csv << i << ',' << it.report.kl << ',' << it.report.wml_kl << ',' << it.report.step << ','
          << it.metrics.policy_entropy << ',' << it.metrics.outcome_entropy << ',' << it.metrics.reward_mean << ','
          << it.report.ess << ',' << (repaired ? 1 : 0) << ',' << rss << '\n';
    }
    if (i + 1 == config.iterations) {
      res.final_policy_entropy = learner.policy().entropy();
      res.final_reward = it.metrics.reward_mean;
      res.final_outcome_entropy = it.metrics.outcome_entropy;
    }
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  auto fail = [&](const std::string& what) { res.failures.push_back(what); };
  if (res.non_finite)
    fail(std::to_string(res.non_finite) + " iteration(s) with NaN/inf, first at " +
         std::to_string(res.first_non_finite));
  if (res.late_repairs)
    fail(std::to_string(res.late_repairs) + " covariance repair(s) after iteration " +
         std::to_string(limits.repair_grace) + ", first at " + std::to_string(res.first_late_repair));
  const double kl_limit = limits.kl_factor * config.update.epsilon;
  const auto over = std::count_if(res.kl.begin(), res.kl.end(), [&](double k) { return !(k < kl_limit); });
  if (over) {
    fail(std::to_string(over) + " update(s) with realised KL >= " + std::to_string(kl_limit) + " (max " +
         std::to_string(*std::max_element(res.kl.begin(), res.kl.end())) + ")");
  }
  if (config.iterations > limits.rss_after && res.rss_at_limit_kib > 0) {
    const double growth_mib = static_cast<double>(res.rss_max_after_kib - res.rss_at_limit_kib) / 1024.0;
    if (growth_mib > limits.rss_tolerance_mib) {
      fail("resident memory grew by " + std::to_string(growth_mib) + " MiB after iteration " +
           std::to_string(limits.rss_after));
    }
  }
  return res;
}

void print_header() {
  std::cout << "| task | algorithm | wml_regularization | variance_floor | epsilon | iterations | max KL | median KL | "
               "KL > 10 eps | "
               "repairs (after 50) | NaN/inf | RSS at 100 / end (MiB) | final policy entropy | final reward | "
               "wall (s) | verdict |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
}

void print_row(const SoakResult& r) {
  const double max_kl = r.kl.empty() ? 0 : *std::max_element(r.kl.begin(), r.kl.end());
  const auto big = std::count_if(r.kl.begin(), r.kl.end(), [&](double k) { return k > 10 * r.epsilon; });
  char line[1024];
  std::snprintf(
      line, sizeof line,
      "| %s | %s | %s | %g | %g | %d | %.3g | %.3g | %ld | %d (%d) | %d | %.1f / %.1f | %.1f | %.4g | %.0f | %s |",
      r.task.c_str(), r.algorithm.c_str(), r.regularization.c_str(), r.variance_floor, r.epsilon, r.iterations, max_kl,
      median(r.kl), static_cast<long>(big), r.repairs, r.late_repairs, r.non_finite,
      static_cast<double>(r.rss_at_limit_kib) / 1024.0, static_cast<double>(r.rss_end_kib) / 1024.0,
      r.final_policy_entropy, r.final_reward, r.seconds, r.failures.empty() ? "pass" : "FAIL");
  std::cout << line << std::endl;
  for (const auto& f : r.failures) std::cerr << r.task << " / " << r.algorithm << ": " << f << "\n";
}

}  // namespace
}  // namespace es

int main(int argc, char** argv) {
  using namespace es;
  CLI::App app{"Soak: long runs at each task's defaults must stay sound"};
  std::vector<std::string> tasks, algorithms;
  int iterations = 5000, threads = 2;
  std::uint64_t seed = 1;
  std::string overrides = "{}", csv_dir;
  SoakLimits limits;
  app.add_option("--task", tasks, "tasks (default: all)");
  app.add_option("--algo", algorithms, "algorithms (default: all)");
  app.add_option("--iterations", iterations, "iterations per run")->check(CLI::PositiveNumber);
  app.add_option("--threads", threads, "rollout threads")->check(CLI::PositiveNumber);
  app.add_option("--seed", seed, "seed");
  app.add_option("--config", overrides, "JSON object of configuration keys laid over the task's defaults");
  app.add_option("--csv-dir", csv_dir, "write TASK_ALGO.csv with one row per update here");
  app.add_option("--rss-tolerance-mib", limits.rss_tolerance_mib, "allowed RSS growth after iteration 100");
  CLI11_PARSE(app, argc, argv);
  try {
    if (tasks.empty())
      for (const auto& t : task_registry()) tasks.push_back(t.name);
    if (algorithms.empty()) algorithms = policy_update_names();
    nlohmann::json over;
    try {
      over = nlohmann::json::parse(overrides);
    } catch (const nlohmann::json::parse_error& e) {
      throw InputError(std::string("--config is not valid JSON: ") + e.what());
    }
    print_header();
    bool ok = true;
    for (const auto& task : tasks) {
      for (const auto& algorithm : algorithms) {
        nlohmann::json j = over;
        j["task"] = task;
        j["algorithm"] = algorithm;
        j["iterations"] = iterations;
        j["trials"] = 1;
        j["threads"] = threads;
        j["seed"] = seed;
        const ExperimentConfig config = ExperimentConfig::from_json(j, "soak configuration");
        const std::string csv = csv_dir.empty() ? "" : csv_dir + "/" + task + "_" + algorithm + ".csv";
        const SoakResult r = soak(config, limits, csv);
        print_row(r);
        ok = ok && r.failures.empty();
      }
    }
    return ok ? 0 : 1;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
