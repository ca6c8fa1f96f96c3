#include "engine/learning/learner.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/core/error.hpp"
#include "engine/metrics/metrics.hpp"

namespace es {

Learner::Learner(std::shared_ptr<const Task> task, std::string algorithm, const std::string& outcome, int samples,
                 std::uint64_t seed, std::uint64_t stream)
    : task_(std::move(task)),
      algorithm_(std::move(algorithm)),
      update_(make_policy_update(algorithm_)),
      samples_(samples),
      seed_(mix_seed(seed, stream)),
      rng_(seed_),
      policy_(task_->initial_policy()),
      initial_policy_(policy_) {
  set_outcome(outcome);
  if (samples_ < 2) throw InputError("samples must be at least 2");
}

void Learner::set_outcome(const std::string& name) {
  outcome_ = task_->outcome_index(name);
}

void Learner::set_algorithm(const std::string& name) {
  update_ = make_policy_update(name);
  algorithm_ = name;
}

void Learner::set_samples(int n) {
  if (n < 2) throw InputError("samples must be at least 2");
  samples_ = n;
}

void Learner::set_task(std::shared_ptr<const Task> task) {
  if (task->parameter_dim() != task_->parameter_dim()) throw InputError("new task has another parameter size");
  const std::string outcome = outcome_space().name;
  task_ = std::move(task);
  set_outcome(outcome);
}

std::string Learner::rng_state() const {
  std::ostringstream ss;
  ss << const_cast<Rng&>(rng_).engine();
  return ss.str();
}

void Learner::set_rng_state(const std::string& state, int iteration) {
  std::istringstream ss(state);
  ss >> rng_.engine();
  if (!ss) throw InputError("corrupt generator state in session");
  iteration_ = iteration;
}

const std::vector<MetricField>& metric_fields() {
  static const std::vector<MetricField> fields{
      {"policy_entropy", "the policy entropy", "policy entropy [nats]", &IterationMetrics::policy_entropy},
      {"outcome_entropy", "the outcome entropy", "outcome entropy [nats]", &IterationMetrics::outcome_entropy},
      {"reward_mean", "the mean reward", "mean reward [task units]", &IterationMetrics::reward_mean},
      {"reward_std", "the reward std", "reward std [task units]", &IterationMetrics::reward_std},
      {"kl", "kl", "KL(new || old) [nats]", &IterationMetrics::kl},
      {"eta", "eta", "eta [task units]", &IterationMetrics::eta},
      {"ess", "ess", "effective sample size", &IterationMetrics::ess},
      {"outcome_entropy_knn", "the k-NN outcome entropy", "k-NN outcome entropy [nats]",
       &IterationMetrics::outcome_entropy_knn},
      {"outcome_area", "the outcome area", "outcome area [outcome units^d]", &IterationMetrics::outcome_area}};
  return fields;
}

const MetricField& metric_field(const std::string& key) {
  for (const MetricField& f : metric_fields()) {
    if (key == f.key) return f;
  }
  throw std::out_of_range("no metric '" + key + "'");
}

Vec bounded_outcome(const Vec& o, const OutcomeSpace& space) {
  if (o.size() != space.dim || !o.allFinite()) {
    // A broken outcome is put at the domain's corner (class 0 of a finite space) so that the update stays finite.
    return space.finite || space.lo.size() != space.dim ? Vec(Vec::Zero(space.dim)) : space.lo;
  }
  if (space.finite) return o;
  return o.cwiseMax(space.lo).cwiseMin(space.hi);
}

IterationMetrics measure_iteration(const Gaussian& policy, const Vec& rewards, const Mat& outcomes,
                                   const OutcomeSpace& space) {
  IterationMetrics m;
  m.policy_entropy = policy.entropy();
  if (space.finite) {
    m.outcome_entropy = outcome_entropy_discrete(outcomes, space.classes());
    m.outcome_entropy_knn = m.outcome_entropy;
    m.outcome_area = 0;
  } else {
    m.outcome_entropy = outcome_entropy_gaussian(outcomes);
    m.outcome_entropy_knn = outcome_entropy_knn(outcomes);
    m.outcome_area = outcome_area(outcomes);
  }
  m.reward_mean = rewards.mean();
  m.reward_std = std::sqrt((rewards.array() - m.reward_mean).square().mean());
  return m;
}

namespace {

// The rollouts of the samples `theta` (one per row), sample i with seed mix_seed(seed, i): in
// parallel with a pool, the same numbers either way.
std::vector<Rollout> run_rollouts(const Task& task, const Mat& theta, std::uint64_t seed, bool keep_traces,
                                  ThreadPool* pool) {
  const auto N = static_cast<std::size_t>(theta.rows());
  std::vector<Rollout> rollouts(N);
  auto body = [&](std::size_t i) {
    rollouts[i] = task.rollout(theta.row(static_cast<Eigen::Index>(i)).transpose(), mix_seed(seed, i), keep_traces);
  };
  if (pool && pool->size() > 1) {
    pool->parallel_for(N, body);
  } else {
    for (std::size_t i = 0; i < N; ++i) body(i);
  }
  return rollouts;
}

}  // namespace

void add_traces(IterationResult& it, const Task& task, ThreadPool* pool) {
  if (it.traced) return;
  if (it.rollouts.size() != static_cast<std::size_t>(it.theta.rows())) {
    throw std::logic_error("add_traces: the iteration's rollouts and samples differ");
  }
  it.rollouts = run_rollouts(task, it.theta, it.rollout_seed, true, pool);
  it.traced = true;
}

IterationResult Learner::step(const UpdateSettings& settings, ThreadPool* pool, bool keep_traces,
                              const RewardShaping& shaping) {
  IterationResult res;
  res.policy_before = policy_;
  const auto N = static_cast<std::size_t>(samples_);
  res.theta = policy_.sample(rng_, samples_);
  res.rollout_seed = mix_seed(seed_, static_cast<std::uint64_t>(iteration_));
  res.traced = keep_traces;
  res.rollouts = run_rollouts(*task_, res.theta, res.rollout_seed, keep_traces, pool);

  const OutcomeSpace& space = outcome_space();
  res.rewards.resize(samples_);
  res.outcomes.resize(samples_, space.dim);
  int invalid = 0;
  for (std::size_t i = 0; i < N; ++i) {
    const Rollout& r = res.rollouts[i];
    const auto row = static_cast<Eigen::Index>(i);
    // A rollout that went wrong still has a finite penalty reward; a NaN never reaches the update.
    res.rewards[row] = std::isfinite(r.reward) ? r.reward : -1e9;
    const Vec& o = r.outcomes[static_cast<std::size_t>(outcome_)];
    res.outcomes.row(row) = bounded_outcome(o, space).transpose();
    if (!r.valid || !std::isfinite(r.reward) || !o.allFinite()) ++invalid;
  }
  res.shaped = shaping ? shaping(res.outcomes, space, res.rewards) : res.rewards;

  res.metrics = measure_iteration(policy_, res.rewards, res.outcomes, space);
  res.metrics.iteration = iteration_;
  res.metrics.invalid_samples = invalid;

  UpdateSettings in_reward_units = settings;
  in_reward_units.beta_unit = task_->beta_unit();
  UpdateInput in{policy_, res.theta, res.shaped, res.outcomes, space, rng_, &initial_policy_};
  policy_ = update_->update(in, in_reward_units, res.report);
  if (invalid)
    res.report.warnings.push_back(std::to_string(invalid) +
                                  " sample(s) failed in simulation and got the penalty reward");
  res.policy_after = policy_;
  res.metrics.kl = res.report.kl;
  res.metrics.eta = res.report.eta;
  res.metrics.ess = res.report.ess;
  ++iteration_;
  return res;
}

}  // namespace es
