#pragma once
// Picking a skill by its outcome: given a target outcome o*, the parameters expected to reach it,
// then a rollout of them, and optionally a small local search that improves on them.
//
// Estimate (locally weighted linear regression from outcome to parameters over the library's
// skills, Atkeson, Moore and Schaal 1997): with Gaussian weights w_i = exp(-|o_i - o*|^2 / 2h^2),
// h the distance from o* to its k-th nearest skill outcome (k = neighbours), fit
//     theta_i ~ a + B (o_i - o*)     by weighted least squares (ridge on B only),
// and take theta* = a: where the samples' parameters are locally an affine function of their
// outcomes it is exact, and elsewhere it is the locally weighted mean of the parameters of the
// skills that landed near o*, corrected by the local slope.
//
// A target outside the library's reach (the convex hull of its outcomes, outcome_reach.hpp) is
// replaced by the nearest point of the hull, and the result says so.
//
// Refinement (--refine N): N more rollouts of episodic REPS on the objective
//     R_sel(theta) = -|o(theta) - o*| - reward_weight * diag(O) * max(0, (med R_lib - R(theta)) / |med R_lib|),
// the distance to the target in the outcome's units, less a penalty for task rewards below the
// library's median (relative to it, in units of the outcome domain's diagonal diag(O)): a skill
// that reaches the target by being bad at the task loses to one nearly as close that is not, and
// no reward above the median buys distance. The search starts from N(theta*, Sigma_loc), Sigma_loc
// the weighted covariance of the regression's residuals (the library's local spread around
// theta*), with the KL bound epsilon keeping each step near the last. The answer is the best
// rollout seen, the estimate's own included, by R_sel.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/library/outcome_reach.hpp"
#include "engine/library/skill_library.hpp"

namespace es {

// The local search's smallest batch: a learner iteration needs limits::kMinSamples samples.
inline constexpr int kMinSamplesForRefine = 4;

struct SelectionSettings {
  int neighbours = 20;         // k of the bandwidth h
  int refine = 0;              // rollouts of the local search (0: the estimate only)
  int refine_batch = 10;       // samples per REPS iteration of the local search
  double epsilon = 0.5;        // its KL bound
  double reward_weight = 0.1;  // of the relative reward penalty in R_sel
  std::uint64_t seed = 1;
};

struct LocalEstimate {
  Vec theta;      // a: the estimate at the target
  Mat local_cov;  // weighted residual covariance (D x D)
  double bandwidth = 0;
  double effective_neighbours = 0;  // (sum w)^2 / sum w^2
};

// The regression above, at `target` (no rollout). Requires library.size() >= 1.
LocalEstimate estimate_parameters(const SkillLibrary& library, const Vec& target, int neighbours);

struct SelectionResult {
  Vec requested;          // the target as asked
  Vec target;             // the target used: requested, or the nearest point of the reach
  bool inside = true;     // requested was inside the library's reach
  std::string message;    // set when the target was moved
  Vec theta;              // the parameters answered
  Vec achieved;           // their rollout's outcome
  double reward = 0;      // their rollout's reward
  double distance = 0;    // |achieved - requested|
  Vec estimate_achieved;  // the estimate's own rollout (before refinement)
  double estimate_distance = 0;
  int rollouts = 0;   // rollouts made (1 + refine)
  bool valid = true;  // the answered rollout was a valid simulation
};

// `task` must be the library's task (library.make_task()). Thread-safe for distinct calls.
SelectionResult select_skill(const std::shared_ptr<const Task>& task, const SkillLibrary& library,
                             const OutcomeReach& reach, const Vec& target, const SelectionSettings& settings);

// The q-quantile of v (linear interpolation between order statistics); v non-empty.
double quantile(std::vector<double> v, double q);

// Targets for measuring a library: `count` points drawn uniformly inside its reach ("hull"), or
// uniformly over the outcome space's region of interest ("region": OutcomeSpace::region_lo/hi,
// the domain box when the task gives none).
std::vector<Vec> draw_targets(const std::string& kind, const OutcomeReach& reach, const OutcomeSpace& space, int count,
                              std::uint64_t seed);

}  // namespace es
