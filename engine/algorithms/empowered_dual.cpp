#include "engine/algorithms/empowered_dual.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace es {
namespace {

// log sum exp(x) with the maximum subtracted; also returns softmax(x).
double log_sum_exp(const Vec& x, Vec* softmax) {
  const double m = x.maxCoeff();
  const Vec e = (x.array() - m).exp();
  const double s = e.sum();
  if (softmax) *softmax = e / s;
  return m + std::log(s);
}

}  // namespace

EmpoweredDual::EmpoweredDual(Vec R, Mat phi, Mat grid_phi, double log_cell_volume, double epsilon,
                             double beta)
    : R_(std::move(R)), phi_(std::move(phi)), grid_phi_(std::move(grid_phi)),
      log_cell_volume_(log_cell_volume), epsilon_(epsilon), beta_(beta) {
  if (R_.size() < 2) throw std::invalid_argument("EmpoweredDual: need at least two samples");
  if (phi_.rows() != R_.size() || grid_phi_.cols() != phi_.cols()) {
    throw std::invalid_argument("EmpoweredDual: feature sizes do not match");
  }
  if (phi_.cols() > 0 && !(beta_ > 0)) throw std::invalid_argument("EmpoweredDual: beta must be positive");
  if (!(epsilon_ > 0)) throw std::invalid_argument("EmpoweredDual: epsilon must be positive");
  if (!R_.allFinite()) throw std::invalid_argument("EmpoweredDual: rewards must be finite");
  reward_scale_ = std::max(R_.maxCoeff() - R_.minCoeff(), 1e-12 * (1.0 + R_.cwiseAbs().maxCoeff()));
}

EmpoweredDual::EmpoweredDual(Vec R, double epsilon)
    : EmpoweredDual(R, Mat(R.size(), 0), Mat(1, 0), 0.0, epsilon, 1.0) {}

DualEvaluation EmpoweredDual::evaluate(double eta, const Vec& mu, bool with_hessian) const {
  const auto N = static_cast<double>(R_.size());
  const Eigen::Index K = phi_.cols();
  DualEvaluation ev;
  const Vec a = (K ? Vec(R_ + phi_ * mu) : R_) / eta;
  const double lse_a = log_sum_exp(a, &ev.weights);
  const Vec& w = ev.weights;
  const double mean_a = w.dot(a);
  ev.value = eta * epsilon_ + eta * (lse_a - std::log(N));
  ev.gradient = Vec::Zero(1 + K);
  ev.gradient[0] = epsilon_ + lse_a - std::log(N) - mean_a;
  if (K) {
    const Vec b = -(grid_phi_ * mu) / beta_;
    const double lse_b = log_sum_exp(b, &ev.grid_density);
    ev.value += beta_ * (lse_b + log_cell_volume_);
    const Vec Ew = phi_.transpose() * w;
    const Vec Eq = grid_phi_.transpose() * ev.grid_density;
    ev.gradient.tail(K) = Ew - Eq;
    if (with_hessian) {
      ev.hessian = Mat::Zero(1 + K, 1 + K);
      const Vec ac = a.array() - mean_a;
      ev.hessian(0, 0) = w.dot(ac.cwiseAbs2()) / eta;
      const Mat pc = phi_.rowwise() - Ew.transpose();
      const Mat gc = grid_phi_.rowwise() - Eq.transpose();
      ev.hessian.bottomRightCorner(K, K) = pc.transpose() * w.asDiagonal() * pc / eta +
                                           gc.transpose() * ev.grid_density.asDiagonal() * gc / beta_;
      const Vec cross = -(pc.transpose() * w.cwiseProduct(ac)) / eta;
      ev.hessian.block(1, 0, K, 1) = cross;
      ev.hessian.block(0, 1, 1, K) = cross.transpose();
    }
  } else if (with_hessian) {
    const Vec ac = a.array() - mean_a;
    ev.hessian = Mat::Constant(1, 1, w.dot(ac.cwiseAbs2()) / eta);
  }
  return ev;
}

double EmpoweredDual::solve_reps_eta(double eta0) const {
  EmpoweredDual reps(R_, epsilon_);
  return reps.solve(eta0, Vec()).eta;
}

DualSolution EmpoweredDual::solve(double eta0, const Vec& mu0, double tolerance, int max_iterations) const {
  const Eigen::Index K = phi_.cols();
  // eta lives in (eta_min, eta_max): below eta_min the weights are one-hot to machine
  // precision, above eta_max they are uniform; both bounds scale with the reward spread.
  const double eta_min = 1e-8 * reward_scale_, eta_max = 1e8 * reward_scale_;
  double eta = std::clamp(std::isfinite(eta0) && eta0 > 0 ? eta0 : reward_scale_, eta_min, eta_max);
  Vec mu = (mu0.size() == K) ? mu0 : Vec(Vec::Zero(K));

  DualEvaluation ev = evaluate(eta, mu);
  double lambda = 1e-8;  // Levenberg-Marquardt damping, relative to the Hessian's diagonal
  DualSolution sol;
  int it = 0;
  for (; it < max_iterations; ++it) {
    // Convergence on the gradient in natural units: nats for eta, feature expectations for mu.
    if (ev.gradient.lpNorm<Eigen::Infinity>() < tolerance) break;
    if (eta <= eta_min * 1.0000001 && ev.gradient[0] > 0 &&
        (K == 0 || ev.gradient.tail(K).lpNorm<Eigen::Infinity>() < tolerance)) {
      break;  // the KL bound is inactive: all returns equal, or a single best sample
    }
    const Vec diag = ev.hessian.diagonal().cwiseMax(1e-300);
    bool accepted = false;
    for (int attempt = 0; attempt < 60; ++attempt) {
      Mat H = ev.hessian;
      H.diagonal() += lambda * diag + Vec::Constant(1 + K, 1e-300);
      const Vec step = -H.ldlt().solve(ev.gradient);
      if (!step.allFinite()) {
        lambda = std::max(lambda * 10, 1e-12);
        continue;
      }
      // Backtracking keeps eta positive and requires a decrease of g.
      double t = 1.0;
      for (int ls = 0; ls < 30; ++ls, t *= 0.5) {
        const double eta_new = eta + t * step[0];
        if (!(eta_new > eta_min) || eta_new > eta_max) continue;
        const Vec mu_new = K ? Vec(mu + t * step.tail(K)) : mu;
        DualEvaluation trial = evaluate(eta_new, mu_new);
        if (std::isfinite(trial.value) && trial.value <= ev.value + 1e-4 * t * ev.gradient.dot(step)) {
          eta = eta_new;
          mu = mu_new;
          ev = std::move(trial);
          accepted = true;
          break;
        }
      }
      if (accepted) {
        lambda = std::max(lambda * 0.1, 1e-12);
        break;
      }
      lambda *= 10;
    }
    if (!accepted) {
      // No descent possible at this precision: if eta is pinned at its lower bound, let it sit.
      if (eta_min * 2 > eta) eta = eta_min;
      break;
    }
  }
  sol.eta = eta;
  sol.mu = mu;
  sol.value = ev.value;
  sol.weights = ev.weights;
  sol.grid_density = ev.grid_density;
  sol.gradient_norm = ev.gradient.lpNorm<Eigen::Infinity>();
  sol.iterations = it;
  sol.converged = sol.gradient_norm < tolerance * 10;
  const auto N = static_cast<double>(R_.size());
  double kl = 0;
  for (Eigen::Index i = 0; i < sol.weights.size(); ++i) {
    if (sol.weights[i] > 0) kl += sol.weights[i] * std::log(N * sol.weights[i]);
  }
  sol.sample_kl = kl;
  return sol;
}

}  // namespace es
