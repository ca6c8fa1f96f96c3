#pragma once
// One learner: a task, a search distribution and a policy update, stepped one iteration at a
// time (sample, roll out in parallel, measure, update). Used by the command line for each
// trial and by the interactive session.
#include <functional>
#include <memory>
#include <vector>

#include "engine/algorithms/policy_update.hpp"
#include "engine/core/thread_pool.hpp"
#include "engine/tasks/task.hpp"

namespace es {

struct IterationMetrics {
  int iteration = 0;
  double policy_entropy = 0;
  double outcome_entropy = 0;      // Gaussian fit (discrete plug-in for finite spaces)
  double outcome_entropy_knn = 0;  // Kozachenko-Leonenko (continuous spaces)
  double outcome_area = 0;         // convex hull (2-D) or range (1-D)
  double reward_mean = 0, reward_std = 0;
  double kl = 0, eta = 0, ess = 0;
  int invalid_samples = 0;
};

// The real-valued metrics of an iteration, one entry each: the key files use (curves.csv's column,
// session files' and snapshots' field), what a message calls it, and an axis label with its unit.
// Every writer and reader of IterationMetrics walks this table, in curves.csv's column order.
struct MetricField {
  const char* key;
  const char* description;
  const char* label;
  double IterationMetrics::*member;
};
const std::vector<MetricField>& metric_fields();
// The field of `key`; throws std::out_of_range for a key that is not a metric.
const MetricField& metric_field(const std::string& key);

struct IterationResult {
  IterationMetrics metrics;
  Gaussian policy_before, policy_after;
  Mat theta;     // N x D
  Vec rewards;   // extrinsic rewards
  Vec shaped;    // rewards the update saw (extrinsic + feedback utility)
  Mat outcomes;  // N x d, in the learner's outcome space
  std::vector<Rollout> rollouts;
  UpdateReport report;
  // Rollout i ran with seed mix_seed(rollout_seed, i); `traced` when every rollout kept its trace.
  std::uint64_t rollout_seed = 0;
  bool traced = false;
};

// Runs an iteration's rollouts again with their traces, on the task that made them: a rollout's
// numbers do not depend on whether it keeps its trace (a test checks every task), so only the
// traces are new. For a live session that traces only the iterations a frame can show.
void add_traces(IterationResult& it, const Task& task, ThreadPool* pool);

// Maps the iteration's outcomes (and their extrinsic rewards) to the rewards the update sees;
// the human-feedback model plugs in here.
using RewardShaping = std::function<Vec(const Mat& outcomes, const OutcomeSpace& space, const Vec& rewards)>;

class Learner {
 public:
  // `task` must outlive the learner. `stream` separates trials of one seed.
  Learner(std::shared_ptr<const Task> task, std::string algorithm, const std::string& outcome, int samples,
          std::uint64_t seed, std::uint64_t stream);

  // Runs one iteration. With a pool, rollouts run in parallel; results do not depend on it.
  IterationResult step(const UpdateSettings& settings, ThreadPool* pool, bool keep_traces,
                       const RewardShaping& shaping = {});

  int iteration() const { return iteration_; }
  const Gaussian& policy() const { return policy_; }
  void set_policy(const Gaussian& g) { policy_ = g; }
  const Task& task() const { return *task_; }
  const std::shared_ptr<const Task>& task_ptr() const { return task_; }
  int outcome_index() const { return outcome_; }
  const OutcomeSpace& outcome_space() const { return task_->outcome_spaces()[static_cast<std::size_t>(outcome_)]; }
  const std::string& algorithm() const { return algorithm_; }
  int samples() const { return samples_; }

  // Changes take effect at the next iteration.
  void set_outcome(const std::string& name);
  void set_algorithm(const std::string& name);
  void set_samples(int n);
  // Swaps the task (e.g. new obstacles) keeping policy and iteration count.
  void set_task(std::shared_ptr<const Task> task);

  nlohmann::json update_state() const { return update_->state(); }
  void restore_update_state(const nlohmann::json& j) { update_->restore(j); }
  // The generator's state, for saving and restoring a session exactly.
  std::string rng_state() const;
  void set_rng_state(const std::string& state, int iteration);

 private:
  std::shared_ptr<const Task> task_;
  std::string algorithm_;
  std::unique_ptr<PolicyUpdate> update_;
  int outcome_ = 0;
  int samples_ = 50;
  std::uint64_t seed_;
  Rng rng_;
  Gaussian policy_;
  Gaussian initial_policy_;  // the scale of the update's variance floor
  int iteration_ = 0;
};

// The outcome as the learner sees it: a continuous outcome is projected into its space's bounded
// domain box (Sec. III's bounded outcome space), so that the update, the metrics and the files all
// see the same points. A task's outcome beyond the box (a return off the table, a stroke that
// missed: see each task's outcome definitions) lands on the box's border.
Vec bounded_outcome(const Vec& outcome, const OutcomeSpace& space);

// Evaluates all metrics on one iteration's samples.
IterationMetrics measure_iteration(const Gaussian& policy, const Vec& rewards, const Mat& outcomes,
                                   const OutcomeSpace& space);

}  // namespace es
