#pragma once
// A learning session for the interactive app, after MuJoCo's `simulate`: a learner thread, the
// UI thread, and ONE mutex between them. That mutex guards exactly two things:
//   - `PendingCommands`, written by the UI (beta, epsilon, outcome space, algorithm, pause,
//     step, reset, ...) and applied by the learner thread at a safe point, between iterations;
//   - a shared_ptr to the latest immutable `Snapshot`, replaced by the learner thread after each
//     iteration and copied (the pointer only) by the UI, which then reads it without any lock.
// Nothing else is shared: the Learner, the task and the thread pool belong to the learner thread.
// A snapshot's last iteration and the full chunks of its metric history are immutable (pointers
// to const) and also held by the learner thread's next snapshots, which is why publishing copies
// neither the samples' traces nor the whole history.
#include <chrono>
#include <condition_variable>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "engine/feedback/feedback_model.hpp"
#include "engine/learning/experiment_config.hpp"
#include "engine/learning/learner.hpp"
#include "engine/learning/metric_history.hpp"

namespace es {

struct Snapshot {
  ExperimentConfig config;  // as in force for this iteration
  std::string outcome;      // resolved outcome space name
  OutcomeSpace space;
  int iteration = 0;  // number of completed iterations
  bool paused = false;
  Gaussian policy;                   // after the update
  std::shared_ptr<const Task> task;  // the task the rollouts came from
  // Samples, rollouts, update report: shared with the learner thread's copy and the snapshots
  // after it, never copied.
  std::shared_ptr<const IterationResult> last;
  // The latest iteration whose rollouts carry their traces, for the scenes' replay: `last` itself
  // when it has them, which it always has while paused. A session learning faster than
  // kTraceInterval traces only an iteration that far from the last traced one (a frame shows one
  // iteration; rollouts give the same numbers either way).
  std::shared_ptr<const IterationResult> traced;
  MetricHistory history;              // one entry per completed iteration
  std::vector<std::string> messages;  // warnings of the last iteration and command errors
  // Human feedback for the current outcome space (the log and its fitted utility) and the
  // weight alpha of its standardised utility in the rewards.
  std::shared_ptr<const FeedbackModel> feedback;
  double alpha = 0.0;
  // Batches of commands the session had applied when it published this: a UI that shows
  // snapshots at a lower rate than they come shows one that answers a command at once.
  std::uint64_t commands = 0;
};

struct PendingCommands {
  std::optional<double> beta, epsilon, alpha;
  std::optional<std::string> outcome, algorithm;
  std::optional<int> samples;
  std::optional<nlohmann::json> task_options;
  std::optional<bool> paused;
  std::optional<double> max_iterations_per_second;  // 0 = as fast as possible
  std::optional<std::uint64_t> seed;                // with reset
  int steps = 0;                                    // single steps requested while paused
  bool reset = false;                               // back to the initial policy (new seed if given)
  std::vector<RankingEvent> rankings;               // confirmed by the user
  int undo_rankings = 0;
  std::vector<std::pair<std::string, std::promise<std::string>>> saves;  // path, error ("" = ok)
  bool empty() const;
};

class LearningSession {
 public:
  // While learning, the shortest time between two traced iterations: about twice the live
  // window's redraw rate of a scene.
  static constexpr std::chrono::milliseconds kTraceInterval{33};

  explicit LearningSession(ExperimentConfig config, bool start_paused = false);
  // From a parsed session file (see load()).
  LearningSession(const nlohmann::json& saved, bool start_paused, const std::string& context);
  ~LearningSession();
  LearningSession(const LearningSession&) = delete;
  LearningSession& operator=(const LearningSession&) = delete;

  // The latest snapshot; never null. Cheap: copies a pointer under the lock.
  std::shared_ptr<const Snapshot> snapshot() const;

  // Commands: recorded under the lock, applied before the next iteration.
  void set_beta(double beta);
  void set_epsilon(double epsilon);
  void set_outcome(const std::string& name);
  void set_algorithm(const std::string& name);
  void set_samples(int samples);
  void set_task_options(const nlohmann::json& options);
  void set_paused(bool paused);
  void set_rate_limit(double iterations_per_second);
  void step();
  void reset(std::optional<std::uint64_t> seed = std::nullopt);
  // Human feedback (see engine/feedback/feedback_model.hpp).
  void add_ranking(const RankingEvent& event);
  void undo_ranking();
  void set_alpha(double alpha);

  // Writes the whole session (configuration, policy, generator and update state, metric history,
  // feedback logs, obstacles) as JSON, atomically, at the next safe point. The future holds ""
  // on success or the error message.
  std::future<std::string> save(const std::string& path);
  // Restores a saved session exactly: continuing it gives the numbers the original would have.
  // Throws InputError with a clear message for a missing, broken or foreign file.
  static std::unique_ptr<LearningSession> load(const std::string& path, bool start_paused = true);

  // Waits until at least n iterations are complete (tests, headless use).
  bool wait_for_iteration(int n, std::chrono::milliseconds timeout) const;

 private:
  // The learner thread and its rollout pool, both below the window's priority.
  void start_threads();
  void run();
  template <class F>
  void command(F&& f);
  // Learner-thread only.
  void apply(PendingCommands& c, std::vector<std::string>& messages);
  void rebuild_learner();
  void publish(std::shared_ptr<const IterationResult> last, std::vector<std::string> messages);
  // Paused on an iteration that was not traced: traces it now, so that the scene shows the very
  // samples the samples panel ranks.
  void trace_last();
  FeedbackModel& feedback_for_current_space();
  nlohmann::json to_json() const;

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  PendingCommands pending_;                  // guarded by mutex_
  std::shared_ptr<const Snapshot> current_;  // guarded by mutex_
  bool quit_ = false;                        // guarded by mutex_

  // Owned by the learner thread after construction.
  ExperimentConfig config_;
  std::string outcome_;
  bool paused_ = false;
  double max_rate_ = 0.0;
  std::shared_ptr<const Task> task_;
  std::unique_ptr<Learner> learner_;
  std::unique_ptr<ThreadPool> pool_;
  MetricHistory history_;
  std::map<std::string, FeedbackModel> feedback_;  // one log per outcome space
  std::shared_ptr<const IterationResult> last_;    // kept in snapshots published for commands
  std::shared_ptr<const IterationResult> traced_;  // the latest traced iteration (Snapshot::traced)
  std::shared_ptr<const Task> last_task_;          // the task last_'s rollouts ran on
  std::chrono::steady_clock::time_point traced_at_{};
  std::vector<std::string> unreported_;  // messages not yet in an iteration's snapshot
  std::uint64_t commands_ = 0;           // batches applied (Snapshot::commands)
  double alpha_ = 0.0;
  std::thread thread_;
};

}  // namespace es
