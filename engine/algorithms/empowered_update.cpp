#include "engine/algorithms/empowered_update.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "engine/algorithms/algorithm_registry.hpp"
#include "engine/algorithms/empowered_dual.hpp"
#include "engine/algorithms/reps_update.hpp"
#include "engine/core/limits.hpp"
#include "engine/outcomes/rbf_features.hpp"

namespace es {
namespace {

std::string format_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

}  // namespace

DualSolution solve_on_grid(const Vec& rewards, const Mat& phi, const RbfFeatures& features, const OutcomeGrid& grid,
                           double epsilon, double beta, double eta0, DualWorkspace* fine, DualWorkspace* coarse) {
  const EmpoweredDual dual(rewards, phi, features.evaluate_on_grid(grid), grid.log_cell_volume, epsilon, beta, fine);
  const Vec mu0 = Vec::Zero(phi.cols());
  if (grid.cells_per_axis >= 16) {
    const OutcomeGrid coarse_grid = OutcomeGrid::make(grid.lo, grid.hi, grid.cells_per_axis / 2);
    const EmpoweredDual coarse_dual(rewards, phi, features.evaluate_on_grid(coarse_grid), coarse_grid.log_cell_volume,
                                    epsilon, beta, coarse);
    const DualSolution start = coarse_dual.solve(eta0, mu0, 1e-6, 30);
    if (start.converged) {
      DualSolution sol = dual.solve(start.eta, start.mu);
      if (sol.converged) return sol;
    }
  }
  return dual.solve(eta0, mu0);
}

DualVerdict judge_dual_solution(const DualSolution& sol, double epsilon, std::string& warning) {
  warning.clear();
  if (sol.converged) return DualVerdict::use;
  const std::string where = "gradient " + format_number(sol.gradient_norm) + ", sample KL " +
                            format_number(sol.sample_kl) + " for epsilon " + format_number(epsilon);
  const bool kl_broken = !(sol.sample_kl <= epsilon * (1 + 1e-6));
  if (sol.gradient_norm > 1e-4 || !std::isfinite(sol.gradient_norm) || kl_broken) {
    warning = "eq. 7 dual did not converge (" + where + "); REPS weights used for this iteration";
    return DualVerdict::fall_back_to_reps;
  }
  warning = "eq. 7 dual stopped short of convergence (" + where + "); its weights are used";
  return DualVerdict::use_with_warning;
}

Mat EmpoweredUpdate::clamp_to_domain(const Mat& outcomes, const OutcomeSpace& space) {
  Mat o = outcomes;
  for (Eigen::Index a = 0; a < o.cols(); ++a) {
    o.col(a) = o.col(a).cwiseMax(space.lo[a]).cwiseMin(space.hi[a]);
  }
  return o;
}

OutcomeGrid EmpoweredUpdate::integration_grid(const Mat& outcomes, const OutcomeSpace& space, const UpdateSettings& s) {
  const int cells = space.dim == 1 ? s.cells_1d : s.cells_2d;
  if (s.integration_domain == IntegrationDomain::kFixed) return OutcomeGrid::make(space.lo, space.hi, cells);
  // Adaptive: the RBF bandwidths shrink with the outcome spread, and a grid over the whole
  // domain would stop resolving them (cells of centimetres against features of millimetres).
  Vec lo = outcomes.colwise().minCoeff().transpose();
  Vec hi = outcomes.colwise().maxCoeff().transpose();
  const Vec full = space.hi - space.lo;
  for (Eigen::Index a = 0; a < lo.size(); ++a) {
    const double extent = std::max(hi[a] - lo[a], 1e-9 * full[a]);
    lo[a] = std::max(space.lo[a], lo[a] - s.domain_margin * extent);
    hi[a] = std::min(space.hi[a], hi[a] + s.domain_margin * extent);
    if (!(hi[a] > lo[a])) {  // all outcomes on the border of the domain
      lo[a] = std::max(space.lo[a], hi[a] - 1e-9 * full[a]);
      hi[a] = std::min(space.hi[a], lo[a] + 1e-9 * full[a]);
    }
  }
  return OutcomeGrid::make(lo, hi, cells);
}

Gaussian EmpoweredUpdate::update(const UpdateInput& in, const UpdateSettings& s, UpdateReport& report) {
  report.algorithm = name();
  const double beta = s.reward_beta();
  report.beta = beta;
  if (!(beta > 0)) {
    // beta = 0 is REPS exactly (the dual's outcome term is undefined there); no features are
    // drawn, so the generator advances exactly as REPS' does.
    const DualSolution sol = EmpoweredDual(in.rewards, s.epsilon).solve(eta_, Vec());
    eta_ = sol.eta;
    return fit_dual_solution(in, s, sol, report);
  }

  const Eigen::Index N = in.theta.rows();
  const double eta0 = solve_reps_eta(in.rewards, s.epsilon, eta_).eta;
  Mat phi;
  DualSolution sol;
  if (in.space.finite) {
    const int M = in.space.classes();
    phi = Mat::Zero(N, M);
    for (Eigen::Index i = 0; i < N; ++i) {
      const int c = std::clamp(static_cast<int>(std::lround(in.outcomes(i, 0))), 0, M - 1);
      phi(i, c) = 1.0;
    }
    report.cells = M;
    sol = EmpoweredDual(in.rewards, phi, Mat::Identity(M, M), 0.0, s.epsilon, beta).solve(eta0, Vec::Zero(M));
  } else {
    const OutcomeGrid grid = integration_grid(clamp_to_domain(in.outcomes, in.space), in.space, s);
    // The midpoint rule only "sees" the domain up to the outermost cell centres. An outcome
    // beyond them (on the border, or clamped there) has features no density on the grid can
    // match, and the dual would run off to infinity; so outcomes are taken into that hull.
    Mat o = in.outcomes;
    const Vec half = (grid.hi - grid.lo) / (2.0 * grid.cells_per_axis);
    for (Eigen::Index a = 0; a < o.cols(); ++a) {
      o.col(a) = o.col(a).cwiseMax(grid.lo[a] + half[a]).cwiseMin(grid.hi[a] - half[a]);
    }
    // Bandwidths no narrower than a cell: a feature on coinciding outcomes would otherwise be a
    // spike between cell centres and the dual would diverge (see RbfFeatures::min_bandwidth).
    const RbfFeatures features = RbfFeatures::choose(o, s.features, in.rng, RbfFeatures::min_bandwidth(grid));
    phi = features.evaluate(o);
    report.centers = features.centers();
    report.bandwidths = features.bandwidths();
    report.domain_lo = grid.lo;
    report.domain_hi = grid.hi;
    report.cells = grid.cells_per_axis;
    sol = solve_on_grid(in.rewards, phi, features, grid, s.epsilon, beta, eta0, &fine_workspace_, &coarse_workspace_);
  }
  const Eigen::Index K = phi.cols();
  std::string warning;
  const DualVerdict verdict = judge_dual_solution(sol, s.epsilon, warning);
  if (!warning.empty()) report.warnings.push_back(warning);
  if (verdict == DualVerdict::fall_back_to_reps) {
    report.fallback = true;
    sol = EmpoweredDual(in.rewards, s.epsilon).solve(eta0, Vec());
    sol.mu = Vec::Zero(K);
  }
  eta_ = sol.eta;
  return fit_dual_solution(in, s, sol, report);
}

AlgorithmEntry empowered_algorithm() {
  AlgorithmEntry e;
  e.name = "empowered";
  e.label = "Empowered Skills";
  e.description = "REPS with beta times the outcome entropy (the dual of eq. 7)";
  e.uses_beta = true;
  e.max_parameter_dim = limits::kMaxParameterDim;
  e.make = [] { return std::make_unique<EmpoweredUpdate>(); };
  return e;
}

}  // namespace es
