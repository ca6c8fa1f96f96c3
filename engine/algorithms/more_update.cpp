#include "engine/algorithms/more_update.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/algorithms/algorithm_registry.hpp"
#include "engine/algorithms/empowered_dual.hpp"
#include "engine/algorithms/reps_update.hpp"
#include "engine/core/error.hpp"
#include "engine/core/json_options.hpp"
#include "engine/core/limits.hpp"

namespace es {
namespace {

// The new Gaussian in whitened space for given multipliers, from A = V diag(lambda) V^T.
struct WhitenedPolicy {
  Vec s;     // eigenvalues of Sigma in the basis V
  Vec mean;  // in the basis V
  double kl = 0, entropy = 0;
};

WhitenedPolicy whitened_policy(const Vec& lambda, const Vec& r_v, double eta, double omega) {
  const auto D = static_cast<double>(lambda.size());
  WhitenedPolicy p;
  const Vec f = (eta - 2.0 * lambda.array()).inverse();  // eigenvalues of F
  p.mean = f.cwiseProduct(r_v);
  p.s = (eta + omega) * f;
  const double log_det = p.s.array().log().sum();
  p.kl = 0.5 * (p.s.sum() + p.mean.squaredNorm() - D - log_det);
  p.entropy = 0.5 * (D * std::log(2.0 * std::numbers::pi * std::numbers::e) + log_det);
  return p;
}

// eta > eta_min = 2 max(lambda_max, 0) with KL(pi_eta,omega || q) = epsilon. KL falls as eta grows
// (the dual is convex in eta) and, for omega = 0, grows without bound as eta approaches eta_min:
// there F's largest eigenvalue diverges (lambda_max > 0) or Sigma vanishes. The search runs on
// the gap eta - eta_min in log space; it returns the side with KL <= epsilon.
double eta_for_kl(const Vec& lambda, const Vec& r_v, double omega, double epsilon) {
  const double eta_min = 2.0 * std::max(lambda.maxCoeff(), 0.0);
  const double scale = std::max(1.0, eta_min);
  auto kl = [&](double gap) { return whitened_policy(lambda, r_v, eta_min + gap, omega).kl; };
  double lo = 1e-12 * scale, hi = scale;
  if (kl(lo) <= epsilon) return eta_min + lo;  // the bound is slack even for the greediest step
  while (kl(hi) > epsilon && hi < 1e20 * scale) hi *= 4;
  for (int i = 0; i < 200 && hi / lo > 1 + 1e-13; ++i) {
    const double mid = std::sqrt(lo * hi);
    (kl(mid) > epsilon ? lo : hi) = mid;
  }
  return eta_min + hi;
}

}  // namespace

MoreStep more_step(const Mat& A, const Vec& r, double epsilon, double entropy_target) {
  MoreStep out;
  const Eigen::SelfAdjointEigenSolver<Mat> eig(symmetrized(A));
  if (eig.info() != Eigen::Success || !r.allFinite()) return out;
  const Vec& lambda = eig.eigenvalues();
  const Vec r_v = eig.eigenvectors().transpose() * r;

  double omega = 0.0;
  double eta = eta_for_kl(lambda, r_v, omega, epsilon);
  WhitenedPolicy p = whitened_policy(lambda, r_v, eta, omega);
  if (p.entropy < entropy_target) {
    // Raise omega until the entropy bound holds, re-solving eta for the KL bound each time; the
    // entropy grows with omega along that curve (the dual is convex in omega).
    auto entropy_at = [&](double w) {
      return whitened_policy(lambda, r_v, eta_for_kl(lambda, r_v, w, epsilon), w).entropy;
    };
    double lo = 0.0, hi = 1.0;
    while (entropy_at(hi) < entropy_target && hi < 1e20) hi *= 4;
    out.entropy_reached = entropy_at(hi) >= entropy_target;
    for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
      const double mid = 0.5 * (lo + hi);
      (entropy_at(mid) < entropy_target ? lo : hi) = mid;
    }
    omega = hi;
    eta = eta_for_kl(lambda, r_v, omega, epsilon);
    p = whitened_policy(lambda, r_v, eta, omega);
  }
  const Mat& V = eig.eigenvectors();
  out.eta = eta;
  out.omega = omega;
  out.mean = V * p.mean;
  out.cov = symmetrized(V * p.s.asDiagonal() * V.transpose());
  out.kl = p.kl;
  out.entropy = p.entropy;
  out.ok = p.s.allFinite() && (p.s.array() > 0).all() && out.mean.allFinite();
  return out;
}

nlohmann::json MoreUpdate::state() const {
  nlohmann::json thetas = nlohmann::json::array();
  for (const auto& t : pool_theta_) thetas.push_back(es::to_json(t));
  return {{"pool_theta", thetas},
          {"pool_reward", std::vector<double>(pool_reward_.begin(), pool_reward_.end())},
          {"curvature_subspace", es::to_json(curvature_theta_)}};
}

void MoreUpdate::restore(const nlohmann::json& j) {
  reset();
  for (const auto& t : j.value("pool_theta", nlohmann::json::array())) pool_theta_.push_back(vec_from_json(t));
  for (const auto& r : j.value("pool_reward", nlohmann::json::array())) pool_reward_.push_back(r.get<double>());
  if (pool_theta_.size() != pool_reward_.size()) throw InputError("MORE pool in session is inconsistent");
  if (const auto it = j.find("curvature_subspace"); it != j.end() && !it->empty())
    curvature_theta_ = mat_from_json(*it);
}

Gaussian MoreUpdate::update(const UpdateInput& in, const UpdateSettings& s, UpdateReport& report) {
  report.algorithm = name();
  if (s.more_model != "subspace" && s.more_model != "full")
    throw InputError("unknown more_model '" + s.more_model + "' (valid: subspace, full)");
  const Eigen::Index N = in.theta.rows(), D = in.theta.cols();
  for (Eigen::Index i = 0; i < N; ++i) {
    pool_theta_.push_back(in.theta.row(i).transpose());
    pool_reward_.push_back(in.rewards[i]);
  }
  while (static_cast<int>(pool_theta_.size()) > s.more_pool) {
    pool_theta_.pop_front();
    pool_reward_.pop_front();
  }
  const auto n = static_cast<Eigen::Index>(pool_theta_.size());
  const auto& q = in.policy;
  const auto L = q.chol().triangularView<Eigen::Lower>();
  Mat z(n, D);
  Vec y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    z.row(i) = L.solve(pool_theta_[static_cast<std::size_t>(i)] - q.mean()).transpose();
    y[i] = pool_reward_[static_cast<std::size_t>(i)];
  }
  // MORE is invariant to affine reward scaling: fit on standardised rewards.
  const double ym = y.mean();
  const double ys = std::sqrt((y.array() - ym).square().mean());
  y = (y.array() - ym) / (ys > 0 ? ys : 1.0);

  auto fall_back = [&](const std::string& why) {
    report.warnings.push_back("MORE: " + why + "; REPS step used instead");
    report.fallback = true;
    return fit_dual_solution(in, s, EmpoweredDual(in.rewards, s.epsilon).solve(-1, Vec()), report);
  };

  QuadraticModel model;
  if (s.more_model == "full") {
    model = fit_quadratic(z, y, s.more_ridge);
  } else {
    // The last curvature subspace, span(L_old^-T U_old) in parameter space, in this whitening.
    const Mat start = curvature_theta_.rows() == D ? Mat(q.chol().transpose() * curvature_theta_) : Mat();
    model = fit_quadratic_subspace(z, y, s.more_model_dim, start.size() ? &start : nullptr);
  }
  if (!model.ok) return fall_back("quadratic regression failed");
  curvature_theta_ = model.subspace_dim > 0 && model.subspace_dim < D ? Mat(L.transpose().solve(model.U)) : Mat();

  // Entropy bound in whitened space: H_z = H_theta - log det L.
  const double H_target = s.more_gamma * (q.entropy() - s.more_h0) + s.more_h0;
  const double log_det_L = 0.5 * q.log_det_cov();
  report.entropy_target = H_target;
  // The step is exact in whitened space, but the parameter-space covariance of a policy whose
  // condition number has grown past ~1e12 (long runs: table tennis after ~200 iterations) holds
  // its smallest eigenvalues only to a relative 1e-6-1e-3, which moves the realised KL and entropy
  // off the bounds by as much. The step is then re-aimed inside them, by twice the excess and
  // doubling; a warning says when even that is lost to round-off (condition numbers near 1e18).
  const double kl_tolerance = 1e-9 * s.epsilon, entropy_tolerance = 1e-9 * std::max(1.0, std::abs(H_target));
  double epsilon_aim = s.epsilon, H_aim = H_target, margin = 2.0;
  const Mat& Lm = q.chol();
  Gaussian next;
  MoreStep step;
  for (int attempt = 0; attempt < 4; ++attempt, margin *= 2.0) {
    step = more_step(model.A, model.r, epsilon_aim, H_aim - log_det_L);
    if (!step.ok) return fall_back("no admissible step for the fitted model");
    const Vec mean = q.mean() + Lm * step.mean;
    Mat cov = Lm * step.cov * Lm.transpose();
    // The same floor as the weighted-ML updates (UpdateSettings::variance_floor): without it MORE's
    // policy shrinks below kappa * Sigma_q0 in some directions over thousands of iterations, and the
    // floored REPS step of a later fallback then lifts them at once (a realised KL of 1e10, measured).
    if (in.initial && s.variance_floor > 0) cov += s.variance_floor * in.initial->cov();
    cov = symmetrized(cov);
    if (!mean.allFinite() || !cov.allFinite()) return fall_back("non-finite update");
    try {
      next = Gaussian(mean, cov);
    } catch (const std::invalid_argument&) {
      return fall_back("new covariance not positive definite");
    }
    const double kl_excess = next.kl_to(q) - s.epsilon, entropy_deficit = H_target - next.entropy();
    if (kl_excess <= kl_tolerance && entropy_deficit <= entropy_tolerance) break;
    if (attempt == 3) {
      const Vec d = next.chol().diagonal();
      char what[200];
      std::snprintf(what, sizeof what,
                    "MORE: round-off in the new covariance (condition number >= %.1e) leaves it %.2e above the KL "
                    "bound and %.2e below the entropy target",
                    std::pow(d.maxCoeff() / d.minCoeff(), 2.0), std::max(kl_excess, 0.0),
                    std::max(entropy_deficit, 0.0));
      report.warnings.push_back(what);
      break;
    }
    epsilon_aim = std::max(epsilon_aim - margin * std::max(kl_excess, 0.0), 0.5 * epsilon_aim);
    H_aim += margin * std::max(entropy_deficit, 0.0);
  }
  if (!step.entropy_reached) report.warnings.push_back("MORE: entropy target not reachable within the KL bound");
  report.eta = step.eta;
  report.omega = step.omega;
  report.kl = next.kl_to(q);
  report.weights = Vec::Constant(N, 1.0 / static_cast<double>(N));
  report.ess = static_cast<double>(N);
  report.sample_kl = 0.0;
  report.dual = 0.0;
  return next;
}

AlgorithmEntry more_algorithm() {
  AlgorithmEntry e;
  e.name = "more";
  e.label = "MORE";
  e.description = "MORE: a learned quadratic reward model, KL and entropy bounds";
  e.kl_bounded_weights = false;
  e.keeps_pool = true;
  e.max_parameter_dim = limits::kMaxMoreParameterDim;
  e.make = [] { return std::make_unique<MoreUpdate>(); };
  return e;
}

}  // namespace es
