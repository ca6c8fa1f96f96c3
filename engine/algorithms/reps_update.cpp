#include "engine/algorithms/reps_update.hpp"

#include <cmath>

#include "engine/algorithms/algorithm_registry.hpp"
#include "engine/algorithms/empowered_dual.hpp"
#include "engine/core/limits.hpp"
#include "engine/policy/kl_projection.hpp"
#include "engine/policy/weighted_ml.hpp"

namespace es {

Gaussian fit_weighted_policy(const UpdateInput& in, const UpdateSettings& settings, const Vec& weights,
                             UpdateReport& report) {
  report.weights = weights;
  report.ess = effective_sample_size(weights);
  // The variance floor's factor, sqrt(kappa) L_q0: scaled by the task's initial policy.
  Mat floor_chol;
  if (in.initial && settings.variance_floor > 0) floor_chol = std::sqrt(settings.variance_floor) * in.initial->chol();
  auto fit = weighted_ml(in.theta, weights, in.policy, floor_chol.size() ? &floor_chol : nullptr);
  if (!fit) {
    report.warnings.push_back("weighted ML failed (degenerate weights); policy kept");
    report.fallback = true;
    report.kl = 0.0;
    return in.policy;
  }
  report.missing_directions = fit->missing_directions;
  if (fit->repaired) {
    report.warnings.push_back("covariance repaired: " + std::to_string(fit->missing_directions) +
                              " direction(s) without weight kept the old policy's variance");
  }
  report.wml_kl = fit->policy.kl_to(in.policy);
  report.kl = report.wml_kl;
  report.step = 1.0;
  if (settings.wml_regularization == WmlRegularization::kNone) return fit->policy;
  KlProjection projected = settings.wml_regularization == WmlRegularization::kKlProjection
                               ? project_onto_kl_bound(fit->policy, in.policy, settings.epsilon)
                               : bound_contraction(fit->policy, in.policy, settings.epsilon);
  report.kl = projected.kl;
  report.step = projected.lambda;
  return std::move(projected.policy);
}

Gaussian fit_dual_solution(const UpdateInput& in, const UpdateSettings& settings, const DualSolution& sol,
                           UpdateReport& report) {
  report.eta = sol.eta;
  report.mu = sol.mu;
  report.dual = sol.value;
  report.dual_iterations = sol.iterations;
  report.gradient_norm = sol.gradient_norm;
  report.converged = sol.converged;
  report.sample_kl = sol.sample_kl;
  return fit_weighted_policy(in, settings, sol.weights, report);
}

Gaussian RepsUpdate::update(const UpdateInput& in, const UpdateSettings& s, UpdateReport& report) {
  report.algorithm = name();
  const DualSolution sol = EmpoweredDual(in.rewards, s.epsilon).solve(eta_, Vec());
  eta_ = sol.eta;
  return fit_dual_solution(in, s, sol, report);
}

AlgorithmEntry reps_algorithm() {
  AlgorithmEntry e;
  e.name = "reps";
  e.label = "REPS";
  e.description = "episodic REPS: w ~ exp(R / eta) under the KL bound epsilon";
  e.area_baseline = true;
  e.max_parameter_dim = limits::kMaxParameterDim;
  e.make = [] { return std::make_unique<RepsUpdate>(); };
  return e;
}

}  // namespace es
