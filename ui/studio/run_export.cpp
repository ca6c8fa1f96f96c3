#include "ui/studio/run_export.hpp"

#include "engine/core/error.hpp"

namespace es::studio {

ExperimentResult experiment_result(const Snapshot& s) {
  if (!s.last || s.history.empty()) throw InputError("nothing to export yet: no iteration has completed");
  ExperimentResult r;
  r.config = s.config;
  r.config.trials = 1;
  r.config.iterations = s.iteration;
  // The samples shown are those of the last iteration; a samples command sent since then is in
  // s.config but not in them, and a run directory's reader checks that the two agree.
  r.config.samples = static_cast<int>(s.last->theta.rows());
  r.outcome = s.outcome;
  TrialResult t;
  t.curve = s.history.to_vector();
  t.theta = s.last->theta;
  t.rewards = s.last->rewards;
  t.outcomes = s.last->outcomes;
  t.final_policy = s.policy;
  t.last_update = s.last->report;
  r.trials.push_back(std::move(t));
  // One trial: the across-trial means are the last iteration's values, with no spread.
  const IterationMetrics& m = s.history.back();
  r.policy_entropy = {m.policy_entropy, 0};
  r.outcome_entropy = {m.outcome_entropy, 0};
  r.outcome_entropy_knn = {m.outcome_entropy_knn, 0};
  r.reward = {m.reward_mean, 0};
  r.outcome_area = {m.outcome_area, 0};
  return r;
}

}  // namespace es::studio
