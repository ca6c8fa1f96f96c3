#include "engine/learning/experiment.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <mutex>
#include <sstream>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/json_options.hpp"
#include "engine/tasks/task_registry.hpp"

namespace es {

std::string warning_kind(const std::string& message) {
  std::string kind;
  for (std::size_t i = 0; i < message.size();) {
    const auto c = static_cast<unsigned char>(message[i]);
    const bool starts_number = std::isdigit(c) || ((c == '-' || c == '.') && i + 1 < message.size() &&
                                                   std::isdigit(static_cast<unsigned char>(message[i + 1])));
    if (!starts_number) {
      kind += message[i++];
      continue;
    }
    // A number: digits, a fraction, an exponent.
    ++i;
    while (i < message.size()) {
      const auto d = static_cast<unsigned char>(message[i]);
      const bool exponent_sign = (d == '-' || d == '+') && (message[i - 1] == 'e' || message[i - 1] == 'E');
      if (!(std::isdigit(d) || d == '.' || d == 'e' || d == 'E' || exponent_sign)) break;
      ++i;
    }
    kind += '#';
  }
  return kind;
}

namespace {

MeanStd mean_std(const std::vector<double>& v) {
  MeanStd m;
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  for (double x : v) m.std += (x - m.mean) * (x - m.mean);
  m.std = std::sqrt(m.std / static_cast<double>(v.size()));
  return m;
}

nlohmann::json mean_std_json(const MeanStd& m) {
  return {{"mean", m.mean}, {"std", m.std}};
}

nlohmann::json recorded_json(const std::vector<RecordedIteration>& recorded) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : recorded) {
    out.push_back({{"iteration", r.iteration},
                   {"theta", to_json(r.theta)},
                   {"outcome", to_json(r.outcomes)},
                   {"reward", to_json(r.rewards)},
                   {"update", to_json(static_cast<const OutcomeDensity&>(r.update))}});
  }
  return out;
}

}  // namespace

nlohmann::json dump_record(int trial, const ExperimentConfig& config, const IterationResult& it) {
  const UpdateReport& u = it.report;
  nlohmann::json domain = {{"lo", to_json(u.domain_lo)}, {"hi", to_json(u.domain_hi)}, {"cells", u.cells}};
  return {{"trial", trial},
          {"iteration", it.metrics.iteration},
          {"algorithm", u.algorithm},
          {"beta", config.update.beta},
          {"dual_beta", u.beta},
          {"epsilon", config.update.epsilon},
          {"theta", to_json(it.theta)},
          {"reward", to_json(it.shaped)},
          {"outcome", to_json(it.outcomes)},
          {"centers", to_json(u.centers)},
          {"bandwidths", to_json(u.bandwidths)},
          {"domain", domain},
          {"eta", u.eta},
          {"mu", to_json(u.mu)},
          {"dual", u.dual},
          {"weights", to_json(u.weights)},
          {"kl", u.kl},
          {"sample_kl", u.sample_kl},
          {"wml_kl", u.wml_kl},
          {"kl_projection_step", u.step},
          {"dual_iterations", u.dual_iterations},
          {"dual_converged", u.converged},
          {"warnings", u.warnings},
          {"dual_gradient_norm", u.gradient_norm},
          {"ess", u.ess},
          {"mean_old", to_json(it.policy_before.mean())},
          {"cov_old", to_json(it.policy_before.cov())},
          {"mean_new", to_json(it.policy_after.mean())},
          {"cov_new", to_json(it.policy_after.cov())}};
}

namespace {

// One configuration's share of a batch: its task, its result slots and its dump lines.
struct PreparedRun {
  std::shared_ptr<const Task> task;
  ExperimentResult result;
  std::vector<std::vector<std::string>> dumps;
};

PreparedRun prepare_run(const ExperimentConfig& config) {
  config.validate();
  PreparedRun run;
  run.task = make_task(config.task, config.task_options);
  run.result.config = config;
  run.result.outcome = config.outcome_space();
  run.task->outcome_index(run.result.outcome);  // validate before spending time
  run.result.trials.resize(static_cast<std::size_t>(config.trials));
  run.dumps.resize(static_cast<std::size_t>(config.trials));
  return run;
}

// The first non-finite number of an iteration and what most likely made it so, or "".
std::string non_finite_quantity(const IterationResult& it) {
  const IterationMetrics& m = it.metrics;
  const auto n = std::to_string(it.outcomes.rows());
  auto bad = [](double x) { return !std::isfinite(x); };
  if (bad(m.reward_mean) || bad(m.reward_std)) {
    return "the mean reward is " + format_number(m.reward_mean) + " and its std " + format_number(m.reward_std) +
           ": the rewards overflow (the task's cost options are too large)";
  }
  if (bad(m.policy_entropy)) {
    return "the policy entropy is " + format_number(m.policy_entropy) +
           ": the search distribution's covariance is singular";
  }
  if (!it.policy_after.mean().allFinite() || !it.policy_after.cov().allFinite() || bad(it.policy_after.entropy())) {
    return "the updated policy is not finite (entropy " + format_number(it.policy_after.entropy()) +
           "): the policy update diverged";
  }
  if (bad(m.outcome_entropy) || bad(m.outcome_entropy_knn)) {
    return "the outcome entropy is " + format_number(m.outcome_entropy) + " (k-NN " +
           format_number(m.outcome_entropy_knn) + "): the " + n +
           " outcomes have no spread in some direction (all equal, or on one line, e.g. " +
           "clamped to one edge of the outcome domain)";
  }
  if (bad(m.outcome_area)) return "the outcome area is " + format_number(m.outcome_area);
  if (bad(m.kl) || bad(m.eta) || bad(m.ess)) {
    return "the policy update reported kl " + format_number(m.kl) + ", eta " + format_number(m.eta) + ", ess " +
           format_number(m.ess) + ": its dual diverged";
  }
  if (!it.theta.allFinite()) return "the sampled parameters are not finite";
  return "";
}

// A trial's numerical failure, kept until every job of the batch has stopped.
struct Failure {
  std::size_t run = 0, trial = 0;
  std::string what;
};

struct FailureLog {
  std::mutex mutex;
  std::vector<Failure> failures;
  std::atomic<bool> stop{false};
  void add(std::size_t run, std::size_t trial, std::string what) {
    stop = true;
    std::lock_guard lock(mutex);
    failures.push_back({run, trial, std::move(what)});
  }
  // The lowest-numbered failed trial's, so that the message does not depend on which thread
  // got there first (unless that one was stopped early by another).
  void rethrow(const std::vector<std::string>& names) {
    if (failures.empty()) return;
    const Failure* first = &failures.front();
    for (const auto& f : failures) {
      if (std::tie(f.run, f.trial) < std::tie(first->run, first->trial)) first = &f;
    }
    const std::string prefix = first->run < names.size() ? names[first->run] + ": " : std::string();
    throw NumericalError(prefix + first->what);
  }
};

void run_trial(PreparedRun& run, std::size_t run_index, std::size_t t, ThreadPool* rollout_pool,
               const ExperimentHooks& hooks, bool keep_dump, FailureLog& failures) {
  const ExperimentConfig& config = run.result.config;
  Learner learner(run.task, config.algorithm, run.result.outcome, config.samples, config.seed, t);
  TrialResult& tr = run.result.trials[t];
  const int keep_last = std::max(hooks.keep_last, 1);
  for (int i = 0; i < config.iterations; ++i) {
    if (failures.stop) return;
    IterationResult it = learner.step(config.update, rollout_pool, false);
    if (const std::string what = non_finite_quantity(it); !what.empty()) {
      failures.add(run_index, t,
                   "trial " + std::to_string(t) + ", iteration " + std::to_string(i) + ": " + what +
                       "; the run stops here and writes nothing");
      return;
    }
    tr.curve.push_back(it.metrics);
    tr.warnings += static_cast<int>(it.report.warnings.size());
    for (const auto& w : it.report.warnings) {
      WarningKind& k = tr.warning_kinds[warning_kind(w)];
      if (k.count++ == 0) {
        k.first = w;
        k.trial = static_cast<int>(t);
        k.iteration = i;
      }
    }
    if (keep_dump) run.dumps[t].push_back(dump_record(static_cast<int>(t), config, it).dump());
    const bool periodic = hooks.record_every > 0 && i % hooks.record_every == 0;
    if (periodic || i >= config.iterations - keep_last) {
      tr.recorded.push_back({i, it.theta, it.rewards, it.outcomes, it.report});
    }
    if (i + 1 == config.iterations) {
      tr.theta = std::move(it.theta);
      tr.rewards = std::move(it.rewards);
      tr.outcomes = std::move(it.outcomes);
      tr.last_update = it.report;
    }
    if (hooks.on_iteration) hooks.on_iteration();
  }
  tr.final_policy = learner.policy();
}

// `start`: when the run (or the batch it shares a pool with) began, for wall_seconds.
ExperimentResult finish_run(PreparedRun& run, std::chrono::steady_clock::time_point start,
                            std::vector<std::string>* dump_lines) {
  if (dump_lines) {
    for (auto& d : run.dumps) dump_lines->insert(dump_lines->end(), d.begin(), d.end());
  }
  ExperimentResult& result = run.result;
  std::vector<double> pe, oe, ok, rw, ar;
  for (const auto& tr : result.trials) {
    const auto& last = tr.curve.back();
    pe.push_back(last.policy_entropy);
    oe.push_back(last.outcome_entropy);
    ok.push_back(last.outcome_entropy_knn);
    rw.push_back(last.reward_mean);
    ar.push_back(last.outcome_area);
  }
  result.policy_entropy = mean_std(pe);
  result.outcome_entropy = mean_std(oe);
  result.outcome_entropy_knn = mean_std(ok);
  result.reward = mean_std(rw);
  result.outcome_area = mean_std(ar);
  double log_sum = 0;
  bool all_positive = true;
  for (double a : ar) {
    if (!(a > 0))
      all_positive = false;
    else
      log_sum += std::log(a);
  }
  result.outcome_area_geomean = all_positive && !ar.empty() ? std::exp(log_sum / static_cast<double>(ar.size())) : 0.0;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return std::move(result);
}

}  // namespace

ExperimentResult run_experiment(const ExperimentConfig& config, const ExperimentHooks& hooks,
                                std::vector<std::string>* dump_lines) {
  const auto start = std::chrono::steady_clock::now();
  PreparedRun run = prepare_run(config);
  const bool keep_dump = dump_lines && hooks.dump;
  FailureLog failures;
  ThreadPool pool(static_cast<std::size_t>(config.threads));
  if (config.trials >= config.threads) {
    pool.parallel_for(run.result.trials.size(),
                      [&](std::size_t t) { run_trial(run, 0, t, nullptr, hooks, keep_dump, failures); });
  } else {
    for (std::size_t t = 0; t < run.result.trials.size(); ++t) run_trial(run, 0, t, &pool, hooks, keep_dump, failures);
  }
  failures.rethrow({});
  return finish_run(run, start, dump_lines);
}

std::vector<ExperimentResult> run_experiments(const std::vector<ExperimentConfig>& configs, int threads,
                                              const ExperimentHooks& hooks, const std::vector<std::string>& names) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<PreparedRun> runs;
  runs.reserve(configs.size());
  std::vector<std::pair<std::size_t, std::size_t>> jobs;  // (configuration, trial)
  for (std::size_t c = 0; c < configs.size(); ++c) {
    try {
      runs.push_back(prepare_run(configs[c]));
    } catch (const InputError& e) {
      throw InputError((c < names.size() ? names[c] + ": " : std::string()) + e.what());
    }
    for (int t = 0; t < configs[c].trials; ++t) jobs.emplace_back(c, static_cast<std::size_t>(t));
  }
  FailureLog failures;
  ThreadPool pool(static_cast<std::size_t>(std::max(threads, 1)));
  pool.parallel_for(jobs.size(), [&](std::size_t j) {
    run_trial(runs[jobs[j].first], jobs[j].first, jobs[j].second, nullptr, hooks, false, failures);
  });
  failures.rethrow(names);
  std::vector<ExperimentResult> results;
  for (auto& run : runs) results.push_back(finish_run(run, start, nullptr));  // the batch's wall time
  return results;
}

WarningKinds warning_kinds(const ExperimentResult& r) {
  WarningKinds all;
  for (const auto& t : r.trials) {
    for (const auto& [kind, k] : t.warning_kinds) {
      auto [it, fresh] = all.emplace(kind, k);
      if (!fresh) it->second.count += k.count;  // trials are in order: the first stays the first
    }
  }
  return all;
}

std::vector<std::string> warning_lines(const WarningKinds& kinds) {
  std::vector<std::string> lines;
  for (const auto& [kind, k] : kinds) {
    lines.push_back(k.first + " (" + std::to_string(k.count) + (k.count == 1 ? " time" : " times") +
                    "; first in trial " + std::to_string(k.trial) + ", iteration " + std::to_string(k.iteration) + ")");
  }
  return lines;
}

nlohmann::json summary_json(const ExperimentResult& r) {
  nlohmann::json config = r.config.to_json();
  config["outcome"] = r.outcome;
  int warnings = 0;
  for (const auto& t : r.trials) warnings += t.warnings;
  nlohmann::json kinds = nlohmann::json::array();
  for (const auto& [kind, k] : warning_kinds(r)) kinds.push_back({{"message", k.first}, {"count", k.count}});
  return {{"config", config},
          {"last_iteration",
           {{"policy_entropy", mean_std_json(r.policy_entropy)},
            {"outcome_entropy", mean_std_json(r.outcome_entropy)},
            {"outcome_entropy_knn", mean_std_json(r.outcome_entropy_knn)},
            {"reward", mean_std_json(r.reward)},
            {"outcome_area", mean_std_json(r.outcome_area)},
            {"outcome_area_geomean", r.outcome_area_geomean}}},
          {"warnings", warnings},
          {"warning_kinds", kinds},
          {"wall_seconds", r.wall_seconds}};
}

const std::vector<std::string>& curves_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c{"trial", "iteration"};
    for (const MetricField& f : metric_fields()) c.push_back(f.key);
    return c;
  }();
  return columns;
}

std::string curves_csv(const ExperimentResult& r) {
  std::ostringstream ss;
  ss.precision(17);
  for (std::size_t i = 0; i < curves_columns().size(); ++i) ss << (i ? "," : "") << curves_columns()[i];
  ss << '\n';
  for (std::size_t t = 0; t < r.trials.size(); ++t) {
    for (const auto& m : r.trials[t].curve) {
      ss << t << ',' << m.iteration;
      for (const MetricField& f : metric_fields()) ss << ',' << m.*(f.member);
      ss << '\n';
    }
  }
  return ss.str();
}

nlohmann::json samples_json(const ExperimentResult& r) {
  nlohmann::json trials = nlohmann::json::array();
  for (std::size_t t = 0; t < r.trials.size(); ++t) {
    const auto& tr = r.trials[t];
    trials.push_back({{"trial", t},
                      {"iteration", tr.curve.back().iteration},
                      {"theta", to_json(tr.theta)},
                      {"outcome", to_json(tr.outcomes)},
                      {"reward", to_json(tr.rewards)},
                      {"policy_mean", to_json(tr.final_policy.mean())},
                      {"policy_cov", to_json(tr.final_policy.cov())},
                      {"last_update", to_json(static_cast<const OutcomeDensity&>(tr.last_update))},
                      {"recorded", recorded_json(tr.recorded)}});
  }
  return {{"outcome_space", r.outcome}, {"trials", trials}};
}

void check_finite(const ExperimentResult& r) {
  auto fail = [](const std::string& where, const std::string& what, double x) {
    throw NumericalError(where + ": " + what + " is " + format_number(x) +
                         "; a run directory holds finite numbers only (JSON has no -inf or NaN)");
  };
  auto check = [&](const std::string& where, const std::string& what, double x) {
    if (!std::isfinite(x)) fail(where, what, x);
  };
  auto check_all = [&](const std::string& where, const std::string& what, const Mat& m) {
    for (Eigen::Index i = 0; i < m.size(); ++i) check(where, what, m.data()[i]);
  };
  // What a run directory writes of an update (outcome_density.hpp's fields).
  auto check_update = [&](const std::string& where, const OutcomeDensity& u) {
    std::string what;
    double x = 0;
    if (first_non_finite_field(u, what, x)) fail(where, what, x);
  };
  for (std::size_t t = 0; t < r.trials.size(); ++t) {
    const TrialResult& tr = r.trials[t];
    for (const IterationMetrics& m : tr.curve) {
      const std::string where = "trial " + std::to_string(t) + ", iteration " + std::to_string(m.iteration);
      for (const MetricField& f : metric_fields()) check(where, f.description, m.*(f.member));
    }
    const std::string where = "trial " + std::to_string(t) + ", last iteration";
    check_all(where, "a sample's parameter", tr.theta);
    check_all(where, "a sample's outcome", tr.outcomes);
    check_all(where, "a sample's reward", tr.rewards);
    check_all(where, "the policy mean", tr.final_policy.mean());
    check_all(where, "the policy covariance", tr.final_policy.cov());
    check_update(where, tr.last_update);
    // The recorded iterations go into samples.json as well (its reader refuses what is not finite).
    for (const RecordedIteration& rec : tr.recorded) {
      const std::string at = "trial " + std::to_string(t) + ", recorded iteration " + std::to_string(rec.iteration);
      check_all(at, "a sample's parameter", rec.theta);
      check_all(at, "a sample's outcome", rec.outcomes);
      check_all(at, "a sample's reward", rec.rewards);
      check_update(at, rec.update);
    }
  }
  check("the summary", "the outcome area's geometric mean", r.outcome_area_geomean);
}

bool is_run_directory_entry(const std::filesystem::path& entry) {
  static const char* const kFiles[] = {"summary.json", "curves.csv", "samples.json"};
  const std::string name = entry.filename().string();
  const bool dump = name.size() > 6 && name.compare(name.size() - 6, 6, ".jsonl") == 0 && name[0] != '.';
  if (dump && !std::filesystem::is_directory(entry)) return true;
  for (const char* f : kFiles) {
    if (name == f && !std::filesystem::is_directory(entry)) return true;
    if (is_temporary_of(name, f)) return true;
  }
  if (name.size() > 1 && name[0] == '.' && name.find(".jsonl.") != std::string::npos) return true;
  return false;
}

void check_run_directory_target(const std::filesystem::path& dir, const std::string& what) {
  check_replaceable_directory(dir, is_run_directory_entry, what);
}

void write_run_files(const ExperimentResult& r, const std::filesystem::path& d,
                     const std::map<std::string, std::string>& extra) {
  check_finite(r);
  // Serialised before the first file is written, so that a failure leaves nothing half-done.
  const std::string summary = summary_json(r).dump(2) + "\n";
  const std::string curves = curves_csv(r);
  const std::string samples = samples_json(r).dump() + "\n";
  write_file_atomically(d / "summary.json", summary);
  write_file_atomically(d / "curves.csv", curves);
  write_file_atomically(d / "samples.json", samples);
  for (const auto& [name, contents] : extra) write_file_atomically(d / name, contents);
}

void write_run_directory(const ExperimentResult& r, const std::string& dir,
                         const std::map<std::string, std::string>& extra) {
  check_finite(r);
  check_run_directory_target(dir, "run directory");
  write_directory_atomically(dir, [&](const std::filesystem::path& staging) { write_run_files(r, staging, extra); });
}

}  // namespace es
