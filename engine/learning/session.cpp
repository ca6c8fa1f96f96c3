#include "engine/learning/session.hpp"

#include "engine/core/error.hpp"
#include "engine/tasks/task_registry.hpp"

namespace es {

bool PendingCommands::empty() const {
  return !beta && !epsilon && !alpha && !outcome && !algorithm && !samples && !task_options && !paused &&
         !max_iterations_per_second && !seed && steps == 0 && !reset;
}

LearningSession::LearningSession(ExperimentConfig config, bool start_paused)
    : config_(std::move(config)), paused_(start_paused) {
  config_.validate();
  rebuild_learner();
  pool_ = std::make_unique<ThreadPool>(static_cast<std::size_t>(config_.threads));
  publish(std::nullopt, {});
  thread_ = std::thread([this] { run(); });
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

void LearningSession::set_beta(double v) { command([&](PendingCommands& c) { c.beta = v; }); }
void LearningSession::set_epsilon(double v) { command([&](PendingCommands& c) { c.epsilon = v; }); }
void LearningSession::set_outcome(const std::string& v) { command([&](PendingCommands& c) { c.outcome = v; }); }
void LearningSession::set_algorithm(const std::string& v) { command([&](PendingCommands& c) { c.algorithm = v; }); }
void LearningSession::set_samples(int v) { command([&](PendingCommands& c) { c.samples = v; }); }
void LearningSession::set_task_options(const nlohmann::json& v) { command([&](PendingCommands& c) { c.task_options = v; }); }
void LearningSession::set_paused(bool v) { command([&](PendingCommands& c) { c.paused = v; }); }
void LearningSession::set_rate_limit(double v) { command([&](PendingCommands& c) { c.max_iterations_per_second = v; }); }
void LearningSession::step() { command([&](PendingCommands& c) { ++c.steps; }); }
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
  outcome_ = config_.outcome.empty() ? find_task(config_.task).default_outcome : config_.outcome;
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
  if (c.beta) attempt("beta", [&] {
    if (!std::isfinite(*c.beta) || *c.beta < 0) throw InputError("beta must be a non-negative number");
    config_.update.beta = *c.beta;
  });
  if (c.epsilon) attempt("epsilon", [&] {
    if (!std::isfinite(*c.epsilon) || !(*c.epsilon > 0)) throw InputError("epsilon must be positive");
    config_.update.epsilon = *c.epsilon;
  });
  if (c.algorithm) attempt("algorithm", [&] {
    learner_->set_algorithm(*c.algorithm);
    config_.algorithm = *c.algorithm;
  });
  if (c.outcome) attempt("outcome", [&] {
    learner_->set_outcome(*c.outcome);
    outcome_ = config_.outcome = *c.outcome;
  });
  if (c.samples) attempt("samples", [&] {
    learner_->set_samples(*c.samples);
    config_.samples = *c.samples;
  });
  if (c.task_options) attempt("task options", [&] {
    auto task = std::shared_ptr<const Task>(make_task(config_.task, *c.task_options));
    learner_->set_task(task);
    task_ = task;
    config_.task_options = *c.task_options;
  });
  if (c.paused) paused_ = *c.paused;
  if (c.max_iterations_per_second) max_rate_ = std::max(0.0, *c.max_iterations_per_second);
  if (c.reset) attempt("reset", [&] {
    if (c.seed) config_.seed = *c.seed;
    rebuild_learner();
  });
}

void LearningSession::publish(std::optional<IterationResult> last, std::vector<std::string> messages) {
  auto s = std::make_shared<Snapshot>();
  s->config = config_;
  s->config.outcome = outcome_;
  s->outcome = outcome_;
  s->space = learner_->outcome_space();
  s->iteration = learner_->iteration();
  s->paused = paused_;
  s->policy = learner_->policy();
  s->task = task_;
  s->last = std::move(last);
  s->history = history_;
  s->messages = std::move(messages);
  {
    std::lock_guard lock(mutex_);
    current_ = std::move(s);
  }
  changed_.notify_all();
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
    std::vector<std::string> messages;
    const bool had_commands = !c.empty();
    const bool reset = c.reset;
    apply(c, messages);
    const bool run_one = !paused_ || c.steps > 0;
    if (!run_one) {
      if (had_commands) publish(reset ? std::nullopt : std::optional<IterationResult>(), std::move(messages));
      continue;
    }
    if (max_rate_ > 0) {
      // Rate cap: wait out the rest of this iteration's period, but wake for commands.
      const auto next = last_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                         std::chrono::duration<double>(1.0 / max_rate_));
      std::unique_lock lock(mutex_);
      if (changed_.wait_until(lock, next, [&] { return quit_ || !pending_.empty(); })) {
        if (quit_) return;
        if (c.steps > 1) pending_.steps += c.steps - 1;
        continue;
      }
    }
    last_start = std::chrono::steady_clock::now();
    if (c.steps > 1) {
      std::lock_guard lock(mutex_);
      pending_.steps += c.steps - 1;
    }
    IterationResult it = learner_->step(config_.update, pool_.get(), /*keep_traces=*/true);
    history_.push_back(it.metrics);
    for (const auto& w : it.report.warnings) messages.push_back(w);
    publish(std::move(it), std::move(messages));
  }
}

}  // namespace es
