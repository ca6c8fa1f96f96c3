#include "engine/learning/session.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <random>

#include "engine/algorithms/algorithm_registry.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/json_options.hpp"
#include "engine/core/limits.hpp"
#include "engine/core/thread_priority.hpp"
#include "engine/tasks/task_registry.hpp"

namespace es {

bool PendingCommands::empty() const {
  return !beta && !epsilon && !alpha && !outcome && !algorithm && !samples && !task_options && !paused &&
         !max_iterations_per_second && !seed && steps == 0 && !reset && rankings.empty() && undo_rankings == 0 &&
         saves.empty();
}

LearningSession::LearningSession(ExperimentConfig config, bool start_paused)
    : config_(std::move(config)), paused_(start_paused) {
  config_.validate();
  rebuild_learner();
  start_threads();
}

namespace {
// The learner's threads run in the background of the window (engine/core/thread_priority.hpp).
std::thread background_thread(std::function<void()> body) {
  return std::thread([body = std::move(body)] {
    run_calling_thread_in_background();
    body();
  });
}
}  // namespace

void LearningSession::start_threads() {
  pool_ = std::make_unique<ThreadPool>(static_cast<std::size_t>(config_.threads), background_thread);
  publish(nullptr, {});
  thread_ = background_thread([this] { run(); });
}

LearningSession::~LearningSession() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

std::shared_ptr<const Snapshot> LearningSession::snapshot() const {
  std::lock_guard lock(mutex_);
  return current_;
}

template <class F>
void LearningSession::command(F&& f) {
  {
    std::lock_guard lock(mutex_);
    f(pending_);
  }
  changed_.notify_all();
}

void LearningSession::set_beta(double v) {
  command([&](PendingCommands& c) { c.beta = v; });
}
void LearningSession::set_epsilon(double v) {
  command([&](PendingCommands& c) { c.epsilon = v; });
}
void LearningSession::set_outcome(const std::string& v) {
  command([&](PendingCommands& c) { c.outcome = v; });
}
void LearningSession::set_algorithm(const std::string& v) {
  command([&](PendingCommands& c) { c.algorithm = v; });
}
void LearningSession::set_samples(int v) {
  command([&](PendingCommands& c) { c.samples = v; });
}
void LearningSession::set_task_options(const nlohmann::json& v) {
  command([&](PendingCommands& c) { c.task_options = v; });
}
void LearningSession::set_paused(bool v) {
  command([&](PendingCommands& c) { c.paused = v; });
}
void LearningSession::set_rate_limit(double v) {
  command([&](PendingCommands& c) { c.max_iterations_per_second = v; });
}
void LearningSession::add_ranking(const RankingEvent& e) {
  command([&](PendingCommands& c) { c.rankings.push_back(e); });
}
void LearningSession::undo_ranking() {
  command([&](PendingCommands& c) { ++c.undo_rankings; });
}
void LearningSession::set_alpha(double v) {
  command([&](PendingCommands& c) { c.alpha = v; });
}

std::future<std::string> LearningSession::save(const std::string& path) {
  std::promise<std::string> done;
  auto result = done.get_future();
  command([&](PendingCommands& c) { c.saves.emplace_back(path, std::move(done)); });
  return result;
}

void LearningSession::step() {
  command([&](PendingCommands& c) { ++c.steps; });
}
void LearningSession::reset(std::optional<std::uint64_t> seed) {
  command([&](PendingCommands& c) {
    c.reset = true;
    c.seed = seed;
  });
}

bool LearningSession::wait_for_iteration(int n, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return current_->iteration >= n; });
}

void LearningSession::rebuild_learner() {
  task_ = make_task(config_.task, config_.task_options);
  outcome_ = config_.outcome_space();
  learner_ = std::make_unique<Learner>(task_, config_.algorithm, outcome_, config_.samples, config_.seed, 0);
  history_.clear();
}

void LearningSession::apply(PendingCommands& c, std::vector<std::string>& messages) {
  // Each command is validated on its own; a bad one is reported and the others still apply.
  auto attempt = [&](const char* what, auto&& f) {
    try {
      f();
    } catch (const std::exception& e) {
      messages.push_back(std::string(what) + ": " + e.what());
    }
  };
  // A command is taken only if the configuration it makes is one a run would accept (ranges,
  // epsilon below log(samples)), so that a session never holds what its own file loader refuses.
  auto checked = [&](auto&& change) {
    ExperimentConfig candidate = config_;
    change(candidate);
    candidate.validate();
    config_ = std::move(candidate);
  };
  if (c.beta) attempt("beta", [&] { checked([&](ExperimentConfig& k) { k.update.beta = *c.beta; }); });
  if (c.epsilon) attempt("epsilon", [&] { checked([&](ExperimentConfig& k) { k.update.epsilon = *c.epsilon; }); });
  if (c.algorithm)
    attempt("algorithm", [&] {
      ExperimentConfig candidate = config_;
      candidate.algorithm = *c.algorithm;
      candidate.validate();
      check_algorithm_fits(candidate.algorithm, *task_);
      learner_->set_algorithm(*c.algorithm);
      config_ = std::move(candidate);
    });
  if (c.outcome)
    attempt("outcome", [&] {
      learner_->set_outcome(*c.outcome);
      outcome_ = config_.outcome = *c.outcome;
    });
  if (c.samples)
    attempt("samples", [&] {
      ExperimentConfig candidate = config_;
      candidate.samples = *c.samples;
      candidate.validate();
      learner_->set_samples(*c.samples);
      config_ = std::move(candidate);
    });
  if (c.task_options)
    attempt("task options", [&] {
      auto task = std::shared_ptr<const Task>(make_task(config_.task, *c.task_options));
      learner_->set_task(task);
      task_ = task;
      config_.task_options = *c.task_options;
    });
  if (c.alpha)
    attempt("alpha", [&] {
      if (!(std::abs(*c.alpha) <= limits::kMaxAlpha)) {
        throw InputError("alpha must be in [-" + format_number(limits::kMaxAlpha) + ", " +
                         format_number(limits::kMaxAlpha) + "] (got " + format_number(*c.alpha) + ")");
      }
      alpha_ = *c.alpha;
    });
  for (const auto& e : c.rankings) attempt("ranking", [&] { feedback_for_current_space().add(e); });
  for (int i = 0; i < c.undo_rankings; ++i) {
    if (!feedback_for_current_space().undo()) messages.push_back("undo: no ranking left to undo");
  }
  if (!c.rankings.empty() || c.undo_rankings > 0) feedback_for_current_space().fit();
  if (c.paused) paused_ = *c.paused;
  if (c.max_iterations_per_second) max_rate_ = std::max(0.0, *c.max_iterations_per_second);
  if (c.reset)
    attempt("reset", [&] {
      if (c.seed) config_.seed = *c.seed;
      rebuild_learner();
    });
  for (auto& [path, done] : c.saves) {
    try {
      write_file_atomically(path, to_json().dump(1) + "\n");
      done.set_value("");
    } catch (const std::exception& e) {
      messages.push_back(std::string("save: ") + e.what());
      done.set_value(e.what());
    }
  }
}

FeedbackModel& LearningSession::feedback_for_current_space() {
  auto it = feedback_.find(outcome_);
  if (it == feedback_.end()) it = feedback_.emplace(outcome_, FeedbackModel(learner_->outcome_space())).first;
  return it->second;
}

namespace {
constexpr const char* kSessionFormat = "empowered-skills-session";
constexpr int kSessionVersion = 1;
// Magnitudes beyond any policy or reward a run produces, below where squares and sums overflow:
// |policy mean|, the square root of |policy cov| and MORE's pooled parameters; pooled rewards.
constexpr double kMaxParameter = 1e12;
constexpr double kMaxReward = 1e15;

// A metric as JSON: a number, or "-inf", "inf", "nan" (an app session keeps running where a
// command-line run stops, and JSON has no non-finite numbers: null would not load back).
nlohmann::json metric_json(double x) {
  if (std::isfinite(x)) return x;
  return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
}

double metric_from_json(const nlohmann::json& j, const std::string& what) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const auto& s = j.get_ref<const std::string&>();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  }
  throw InputError(what + " must be a number (or \"-inf\", \"inf\", \"nan\")");
}

// A history entry: "iteration", every metric of metric_fields(), "invalid_samples".
bool is_metric_key(const std::string& key) {
  if (key == "iteration" || key == "invalid_samples") return true;
  for (const MetricField& f : metric_fields()) {
    if (key == f.key) return true;
  }
  return false;
}

nlohmann::json metrics_to_json(const IterationMetrics& m) {
  nlohmann::json j = {{"iteration", m.iteration}, {"invalid_samples", m.invalid_samples}};
  for (const MetricField& f : metric_fields()) j[f.key] = metric_json(m.*(f.member));
  return j;
}

IterationMetrics metrics_from_json(const nlohmann::json& j, int index, const std::string& context) {
  const std::string what = context + ": history[" + std::to_string(index) + "]";
  if (!j.is_object()) throw InputError(what + " must be a JSON object");
  for (const auto& [key, value] : j.items()) {
    if (!is_metric_key(key)) throw InputError(what + ": '" + key + "' is not a metric");
  }
  for (const char* key : {"iteration", "invalid_samples"}) {
    if (!j.contains(key)) throw InputError(what + " has no '" + key + "'");
  }
  for (const MetricField& f : metric_fields()) {
    if (!j.contains(f.key)) throw InputError(what + " has no '" + f.key + "'");
  }
  OptionReader r(j, what);
  IterationMetrics m;
  m.iteration = r.integer("iteration", 0, 0);
  if (m.iteration != index) {
    throw InputError(what + ": 'iteration' is " + std::to_string(m.iteration) + ", expected " + std::to_string(index));
  }
  m.invalid_samples = r.integer("invalid_samples", 0, 0, limits::kMaxSamples);
  for (const MetricField& f : metric_fields()) {
    m.*(f.member) = metric_from_json(j.at(f.key), what + ": '" + f.key + "'");
  }
  return m;
}

// libstdc++ writes a mersenne_twister_engine as its 312 state words and the position in them.
// Checked before it is read back: a state of zeros is a generator that returns 0 for ever, and
// the normal distribution's rejection loop would never end on it.
void check_rng_state(const std::string& state, const std::string& context) {
  const std::string what = context + ": 'rng_state'";
  if (state.size() > 20000) throw InputError(what + " is too long to be a generator state");
  std::vector<std::uint64_t> words;
  const char* p = state.data();
  const char* end = p + state.size();
  while (p < end) {
    while (p < end && *p == ' ') ++p;
    if (p == end) break;
    std::uint64_t x = 0;
    const auto [next, ec] = std::from_chars(p, end, x);
    if (ec != std::errc() || (next < end && *next != ' ')) throw InputError(what + " is not a list of 64-bit numbers");
    words.push_back(x);
    p = next;
  }
  constexpr std::size_t n = std::mt19937_64::state_size;
  if (words.size() != n + 1) {
    throw InputError(what + " must hold " + std::to_string(n + 1) + " numbers (got " + std::to_string(words.size()) +
                     ")");
  }
  if (words[n] > n) throw InputError(what + ": position " + std::to_string(words[n]) + " is beyond the state");
  bool live = (words[0] >> std::mt19937_64::mask_bits) != 0;
  for (std::size_t i = 1; i < n && !live; ++i) live = words[i] != 0;
  if (!live) throw InputError(what + " is all zeros (a generator that never leaves 0)");
}

// MORE's sample pool, or the warm-start eta of REPS and Empowered Skills.
void check_update_state(const nlohmann::json& j, const ExperimentConfig& config, int dim, const std::string& context) {
  const std::string what = context + ": 'update_state'";
  if (!j.is_object()) throw InputError(what + " must be a JSON object");
  OptionReader r(j, what);
  if (find_algorithm(config.algorithm).keeps_pool) {
    const auto* thetas = r.raw("pool_theta");
    const auto* rewards = r.raw("pool_reward");
    const std::size_t n = thetas ? (thetas->is_array() ? thetas->size() : 0) : 0;
    if (thetas && !thetas->is_array()) r.fail("pool_theta", "must be an array");
    if (n > static_cast<std::size_t>(config.update.more_pool)) {
      r.fail("pool_theta", "holds " + std::to_string(n) +
                               " samples, more than more_pool = " + std::to_string(config.update.more_pool));
    }
    if (thetas) finite_matrix(*thetas, what + ".pool_theta", static_cast<Eigen::Index>(n), dim, kMaxParameter);
    if (rewards) {
      finite_vector(*rewards, what + ".pool_reward", static_cast<Eigen::Index>(n), kMaxReward);
    } else if (n > 0) {
      r.fail("pool_reward", "is missing");
    }
    // The last update's curvature subspace (more_model.hpp): D rows of at most D directions.
    if (const auto* basis = r.raw("curvature_subspace"); basis && !basis->empty()) {
      const Mat U = finite_matrix(*basis, what + ".curvature_subspace", dim, -1, kMaxParameter);
      if (U.cols() < 1 || U.cols() > dim)
        r.fail("curvature_subspace", "must hold 1 to " + std::to_string(dim) + " directions");
    }
  } else {
    const double eta = r.number("eta", -1.0);
    if (!(eta == -1.0 || eta > 0)) r.fail("eta", "must be positive, or -1 for none (got " + format_number(eta) + ")");
  }
  r.finish();
}
}  // namespace

nlohmann::json LearningSession::to_json() const {
  nlohmann::json history = nlohmann::json::array();
  for (const auto& m : history_) history.push_back(metrics_to_json(m));
  nlohmann::json feedback = nlohmann::json::object();
  for (const auto& [space, model] : feedback_) feedback[space] = model.to_json();
  nlohmann::json config = config_.to_json();
  config["outcome"] = outcome_;
  return {{"format", kSessionFormat},
          {"version", kSessionVersion},
          {"config", config},
          {"alpha", alpha_},
          {"paused", paused_},
          {"iteration", learner_->iteration()},
          {"rng_state", learner_->rng_state()},
          // The factor is the policy as the update carries it (Gaussian::from_cholesky); the covariance
          // is kept for readers of the file.
          {"policy",
           {{"mean", es::to_json(learner_->policy().mean())},
            {"cov", es::to_json(learner_->policy().cov())},
            {"chol", es::to_json(learner_->policy().chol())}}},
          {"update_state", learner_->update_state()},
          {"history", history},
          {"feedback", feedback}};
}

std::unique_ptr<LearningSession> LearningSession::load(const std::string& path, bool start_paused) {
  const std::string text = read_file(path, limits::kMaxSessionBytes);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("'" + path + "' is not a session file (not valid JSON: " + e.what() + ")");
  }
  const auto format = j.is_object() ? j.find("format") : j.end();
  if (!j.is_object() || format == j.end() || *format != kSessionFormat) {
    throw InputError("'" + path + "' is not an Empowered Skills session file (no \"format\": \"" +
                     std::string(kSessionFormat) + "\")");
  }
  const auto version = j.find("version");
  if (version == j.end() || !version->is_number_integer() || *version != kSessionVersion) {
    throw InputError("'" + path + "' is a session file of an unsupported version");
  }
  return std::make_unique<LearningSession>(j, start_paused, "session '" + path + "'");
}

// A session file is untrusted input: every field is checked, sizes against the task and the
// limits, before anything is built from it.
LearningSession::LearningSession(const nlohmann::json& saved, bool start_paused, const std::string& context)
    : paused_(start_paused) {
  try {
    if (!saved.is_object()) throw InputError(context + " must be a JSON object");
    OptionReader top(saved, context);
    for (const char* key : {"format", "version", "config", "alpha", "paused", "iteration", "rng_state", "policy",
                            "update_state", "history", "feedback"}) {
      top.required(key);
    }
    top.string("format", "");
    top.integer("version", kSessionVersion, kSessionVersion, kSessionVersion);
    top.boolean("paused", false);
    config_ = ExperimentConfig::from_json(top.required("config"), context + ": config");
    std::shared_ptr<const Task> task;
    try {
      task = make_task(config_.task, config_.task_options);
      task->outcome_index(config_.outcome_space());
    } catch (const InputError& e) {
      throw InputError(context + ": config: " + e.what());
    }
    const int dim = task->parameter_dim();
    const double alpha = top.in_range("alpha", 0.0, -limits::kMaxAlpha, limits::kMaxAlpha);
    const int iteration = top.integer("iteration", 0, 0);
    const std::string rng_state = top.string("rng_state", "");
    check_rng_state(rng_state, context);

    const nlohmann::json& policy = top.required("policy");
    OptionReader pr(policy, context + ": policy");
    if (!policy.is_object()) pr.fail("", "must be a JSON object");
    const Vec mean = finite_vector(pr.required("mean"), context + ": policy.mean", dim, kMaxParameter);
    const Mat cov =
        finite_matrix(pr.required("cov"), context + ": policy.cov", dim, dim, kMaxParameter * kMaxParameter);
    const nlohmann::json* chol_json = pr.raw("chol");
    const Mat chol = chol_json ? finite_matrix(*chol_json, context + ": policy.chol", dim, dim, kMaxParameter) : Mat();
    pr.finish();
    for (Eigen::Index a = 0; a < dim; ++a) {
      if (!(cov(a, a) > 0)) throw InputError(context + ": policy.cov has a non-positive variance on its diagonal");
      for (Eigen::Index b = 0; b < a; ++b) {
        if (std::abs(cov(a, b) - cov(b, a)) > 1e-9 * (std::abs(cov(a, b)) + std::abs(cov(b, a)))) {
          throw InputError(context + ": policy.cov is not symmetric");
        }
      }
    }
    std::optional<Gaussian> gaussian;
    if (chol_json) {
      // The factor is the policy as the update carried it (Gaussian::from_cholesky): a collapsed
      // policy's covariance may not factor again. It must be the saved covariance's factor.
      try {
        gaussian = Gaussian::from_cholesky(mean, chol);
      } catch (const std::invalid_argument& e) {
        throw InputError(context + ": policy.chol is not a Cholesky factor (" + e.what() + ")");
      }
      if ((gaussian->cov() - cov).cwiseAbs().maxCoeff() > 1e-9 * cov.cwiseAbs().maxCoeff())
        throw InputError(context + ": policy.chol is not the factor of policy.cov");
    } else {
      gaussian = Gaussian::make_repaired(mean, cov);
      if (!gaussian) throw InputError(context + ": policy.cov is not a covariance (not positive definite)");
    }
    if (!std::isfinite(gaussian->entropy()))
      throw InputError(context + ": policy.cov is not a covariance (not positive definite)");

    check_update_state(top.required("update_state"), config_, dim, context);

    const nlohmann::json& history = top.required("history");
    if (!history.is_array()) throw InputError(context + ": 'history' must be an array");
    // One entry per completed iteration since the last reset, which also reset the count.
    if (history.size() != static_cast<std::size_t>(iteration)) {
      throw InputError(context + ": 'history' has " + std::to_string(history.size()) + " entries for " +
                       std::to_string(iteration) + " iterations");
    }
    std::vector<IterationMetrics> metrics;
    metrics.reserve(history.size());
    for (std::size_t i = 0; i < history.size(); ++i) {
      metrics.push_back(metrics_from_json(history[i], static_cast<int>(i), context));
    }

    const nlohmann::json& feedback = top.required("feedback");
    if (!feedback.is_object()) throw InputError(context + ": 'feedback' must be a JSON object");
    std::map<std::string, FeedbackModel> models;
    for (const auto& [space, model] : feedback.items()) {
      const auto& spaces = task->outcome_spaces();
      int idx = -1;
      try {
        idx = task->outcome_index(space);
      } catch (const InputError& e) {
        throw InputError(context + ": feedback: " + e.what());
      }
      try {
        models.emplace(space, FeedbackModel::from_json(model, spaces[static_cast<std::size_t>(idx)]));
      } catch (const InputError& e) {
        throw InputError(context + ": feedback for '" + space + "': " + e.what());
      }
    }
    top.finish();

    // Everything checked: build.
    rebuild_learner();
    alpha_ = alpha;
    learner_->set_policy(*gaussian);
    learner_->set_rng_state(rng_state, iteration);
    learner_->restore_update_state(top.required("update_state"));
    history_ = MetricHistory(metrics);
    feedback_ = std::move(models);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(context + " is broken: " + e.what());
  }
  start_threads();
}

void LearningSession::publish(std::shared_ptr<const IterationResult> last, std::vector<std::string> messages) {
  auto s = std::make_shared<Snapshot>();
  s->config = config_;
  s->config.outcome = outcome_;
  s->outcome = outcome_;
  s->space = learner_->outcome_space();
  s->iteration = learner_->iteration();
  s->paused = paused_;
  s->policy = learner_->policy();
  s->task = task_;
  s->traced = traced_;  // last itself whenever last has its traces (run, trace_last)
  s->last = std::move(last);
  s->history = history_;
  s->messages = std::move(messages);
  auto fb = feedback_.find(outcome_);
  s->feedback = std::make_shared<const FeedbackModel>(fb != feedback_.end() ? fb->second
                                                                            : FeedbackModel(learner_->outcome_space()));
  s->alpha = alpha_;
  s->commands = commands_;
  {
    std::lock_guard lock(mutex_);
    current_ = std::move(s);
  }
  changed_.notify_all();
}

void LearningSession::trace_last() {
  auto traced = std::make_shared<IterationResult>(*last_);
  add_traces(*traced, *last_task_, pool_.get());
  last_ = traced_ = std::move(traced);
}

void LearningSession::run() {
  auto last_start = std::chrono::steady_clock::now() - std::chrono::hours(1);
  for (;;) {
    PendingCommands c;
    {
      std::unique_lock lock(mutex_);
      // Sleep while paused with nothing to do; wake on any command or on quit.
      changed_.wait(lock, [&] { return quit_ || !pending_.empty() || !paused_; });
      if (quit_) return;
      std::swap(c, pending_);
    }
    // Messages of commands applied while no iteration ran stay pending until the next iteration's
    // snapshot, so a report is never lost between two snapshots.
    std::vector<std::string> messages = std::move(unreported_);
    unreported_.clear();
    const bool had_commands = !c.empty();
    if (had_commands) ++commands_;
    apply(c, messages);
    if (c.reset) {
      last_.reset();
      traced_.reset();
    }
    const bool run_one = !paused_ || c.steps > 0;
    if (!run_one) {
      if (last_ && !last_->traced) trace_last();
      if (had_commands) publish(last_, messages);
      unreported_ = std::move(messages);
      continue;
    }
    if (max_rate_ > 0) {
      // Rate cap: wait out the rest of this iteration's period, but wake for commands.
      const auto next = last_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                         std::chrono::duration<double>(1.0 / max_rate_));
      std::unique_lock lock(mutex_);
      if (changed_.wait_until(lock, next, [&] { return quit_ || !pending_.empty(); })) {
        if (quit_) return;
        pending_.steps += c.steps;  // this iteration did not run: keep its steps for the next pass
        unreported_ = std::move(messages);
        continue;
      }
    }
    last_start = std::chrono::steady_clock::now();
    if (c.steps > 1) {
      std::lock_guard lock(mutex_);
      pending_.steps += c.steps - 1;
    }
    const FeedbackModel& model = feedback_for_current_space();
    const double alpha = alpha_;
    const RewardShaping shaping = [&model, alpha](const Mat& outcomes, const OutcomeSpace&, const Vec& rewards) {
      return model.shape_rewards(rewards, outcomes, alpha);
    };
    const bool trace = paused_ || last_start - traced_at_ >= kTraceInterval;
    IterationResult it = learner_->step(config_.update, pool_.get(), trace, shaping);
    history_.push_back(it.metrics);
    for (const auto& w : it.report.warnings) messages.push_back(w);
    last_ = std::make_shared<const IterationResult>(std::move(it));
    last_task_ = task_;
    if (trace) {
      traced_ = last_;
      traced_at_ = last_start;
    }
    publish(last_, std::move(messages));
  }
}

}  // namespace es
