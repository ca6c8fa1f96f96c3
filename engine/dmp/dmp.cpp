#include "engine/dmp/dmp.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace es {

Dmp::Dmp(DmpConfig config) : config_(config) {
  if (config_.joints < 1 || config_.basis < 1 || !(config_.tau > 0) || !(config_.dt > 0) || config_.substeps < 1) {
    throw std::invalid_argument("Dmp: invalid configuration");
  }
  const int n = config_.basis;
  centers_.resize(n);
  widths_.resize(n);
  // Centres equally spaced in time over the movement, so in phase x = exp(-a_x t / tau).
  for (int i = 0; i < n; ++i) {
    const double t = n == 1 ? 0.5 : static_cast<double>(i) / (n - 1);
    centers_[i] = std::exp(-alpha_x() * t);
  }
  for (int i = 0; i < n; ++i) {
    const double gap = n == 1 ? 0.5 : (i + 1 < n ? centers_[i] - centers_[i + 1] : centers_[i - 1] - centers_[i]);
    widths_[i] = 1.0 / (gap * gap);
  }
  if (config_.tabulate_steps > 0) {
    // Same recurrence as the integrator, so the table reproduces it bit for bit.
    const int points = config_.tabulate_steps * config_.substeps + 1;
    const double h = config_.dt / config_.substeps;
    table_.resize(points, n);
    double x = 1.0;
    for (int i = 0; i < points; ++i) {
      table_.row(i) = forcing_features(x).transpose();
      x += h * (-alpha_x() * x / config_.tau);
    }
  }
}

Vec Dmp::forcing_features(double x) const {
  Vec psi = (-(widths_.array() * (x - centers_.array()).square())).exp();
  const double s = psi.sum();
  return s > 1e-300 ? Vec(psi * (x / s)) : Vec(Vec::Zero(psi.size()));
}

JointTrajectory Dmp::rollout(const DmpParameters& p, const Vec& y0, int steps) const {
  const int J = config_.joints;
  if (p.weights.rows() != J || p.weights.cols() != config_.basis || p.goal.size() != J || y0.size() != J ||
      (p.goal_velocity.size() != 0 && p.goal_velocity.size() != J)) {
    throw std::invalid_argument("Dmp::rollout: parameter sizes do not match the configuration");
  }
  const Vec gdot = p.goal_velocity.size() == J ? p.goal_velocity : Vec(Vec::Zero(J));
  const Vec scale = config_.scale == ForcingScale::kAmplitude ? Vec(p.goal - y0) : Vec(Vec::Ones(J));
  const int points = steps * config_.substeps + 1;

  // The forcing term f at every integration point, then one integrator for both cases.
  RowMat F(points, J);
  if (table_.rows() == points) {
    // f is linear in the weights: one product with the tabulated activations,
    // F = table (points x B) * (W^T diag(s)) (B x J), replaces the per-point sums.
    F.noalias() = table_ * (p.weights.transpose() * scale.asDiagonal());
  } else {
    // The phase x follows the same Euler recurrence as the transformation system.
    const int B = config_.basis;
    const double h = config_.dt / config_.substeps;
    double x = 1.0;
    Vec psi(B);
    for (int point = 0; point < points; ++point) {
      double sum = 0.0;
      for (int b = 0; b < B; ++b) {
        psi[b] = std::exp(-widths_[b] * (x - centers_[b]) * (x - centers_[b]));
        sum += psi[b];
      }
      const double norm = sum > 1e-300 ? x / sum : 0.0;
      for (int j = 0; j < J; ++j) {
        double acc = 0.0;
        for (int b = 0; b < B; ++b) acc += p.weights(j, b) * psi[b];
        F(point, j) = acc * norm * scale[j];
      }
      x += h * (-alpha_x() * x / config_.tau);
    }
  }

  JointTrajectory out;
  out.dt = config_.dt;
  out.position.resize(steps + 1, J);
  out.velocity.resize(steps + 1, J);
  out.acceleration.resize(steps + 1, J);
  integrate(F, p.goal, gdot, y0, steps, out);
  return out;
}

namespace {

// The integrator of Dmp::integrate, joint by joint in scalars: the same operations in the same
// order as the array expressions it replaces (bit for bit the same trajectory), without their
// per-expression overhead on 5-element arrays; with tau = 1 (the reacher's 100 steps of 10 ms)
// the divisions by tau, exact identities there, are left out of the recurrence's dependency chain.
template <bool kUnitTau>
void integrate_joints(const double* F, int J, int steps, int S, double tau, double T, double h, double az, double bz,
                      const double* g, const double* gd, const double* y0, JointTrajectory& out) {
  const auto per_tau = [tau](double v) { return kUnitTau ? v : v / tau; };
  std::vector<double> state(3 * static_cast<std::size_t>(J));
  double* y = state.data();
  double* z = y + J;
  double* zd = z + J;
  for (int j = 0; j < J; ++j) {
    y[j] = y0[j];
    z[j] = 0.0;
  }
  double t = 0.0;
  const double* f = F;  // the forcing row of the current integration point
  auto zdot = [&](double tt) {
    const double to_go = T - tt;
    for (int j = 0; j < J; ++j) zd[j] = per_tau(az * (bz * (g[j] - gd[j] * to_go - y[j]) + tau * gd[j] - z[j]) + f[j]);
  };
  for (int k = 0; k <= steps; ++k) {
    zdot(t);
    for (int j = 0; j < J; ++j) {
      out.position(k, j) = y[j];
      out.velocity(k, j) = per_tau(z[j]);
      out.acceleration(k, j) = per_tau(zd[j]);
    }
    if (k == steps) break;
    for (int s = 0; s < S; ++s) {
      if (s > 0) zdot(t);
      for (int j = 0; j < J; ++j) {
        z[j] += h * zd[j];
        y[j] += per_tau(h * z[j]);
      }
      t += h;
      f += J;
    }
  }
}

}  // namespace

void Dmp::integrate(const RowMat& F, const Vec& goal, const Vec& gdot, const Vec& y0, int steps,
                    JointTrajectory& out) const {
  // Semi-implicit Euler (velocity first, then position with the new velocity), all joints at
  // once; out samples every S-th integration point:
  //   zd = (a_z (b_z (g - gdot (T - t) - y) + tau gdot - z) + f) / tau,  z += h zd,  y += h z / tau.
  const int J = config_.joints, S = config_.substeps;
  const double tau = config_.tau, T = config_.duration;
  const double h = config_.dt / S;
  const double az = alpha_z(), bz = beta_z();
  if (tau == 1.0) {
    integrate_joints<true>(F.data(), J, steps, S, tau, T, h, az, bz, goal.data(), gdot.data(), y0.data(), out);
  } else {
    integrate_joints<false>(F.data(), J, steps, S, tau, T, h, az, bz, goal.data(), gdot.data(), y0.data(), out);
  }
}

DmpParameters Dmp::imitate(const JointTrajectory& demo, bool with_goal_velocity, double ridge) const {
  const int J = config_.joints, B = config_.basis;
  const Eigen::Index K = demo.position.rows();
  if (demo.position.cols() != J || K < 2) {
    throw std::invalid_argument("Dmp::imitate: demonstration does not match the joints");
  }
  DmpParameters p;
  p.goal = demo.position.row(K - 1).transpose();
  p.goal_velocity = with_goal_velocity ? Vec(demo.velocity.row(K - 1).transpose()) : Vec(Vec::Zero(J));
  const Vec y0 = demo.position.row(0).transpose();
  const double tau = config_.tau, T = config_.duration;
  const double az = alpha_z(), bz = beta_z(), ax = alpha_x();

  Mat phi(K, B);
  for (Eigen::Index k = 0; k < K; ++k) {
    const double t = static_cast<double>(k) * demo.dt;
    phi.row(k) = forcing_features(std::exp(-ax * t / tau)).transpose();
  }
  const Mat lhs = phi.transpose() * phi + ridge * Mat::Identity(B, B);
  Eigen::LDLT<Mat> solver(lhs);
  p.weights.resize(J, B);
  for (int j = 0; j < J; ++j) {
    Vec target(K);
    for (Eigen::Index k = 0; k < K; ++k) {
      const double t = static_cast<double>(k) * demo.dt;
      const double gm = p.goal[j] - p.goal_velocity[j] * (T - t);
      target[k] = tau * tau * demo.acceleration(k, j) -
                  az * (bz * (gm - demo.position(k, j)) + tau * p.goal_velocity[j] - tau * demo.velocity(k, j));
    }
    const double s = config_.scale == ForcingScale::kAmplitude ? p.goal[j] - y0[j] : 1.0;
    if (std::abs(s) < 1e-9) {
      p.weights.row(j).setZero();  // the forcing term cannot act on this joint
      continue;
    }
    p.weights.row(j) = (solver.solve(phi.transpose() * target) / s).transpose();
  }
  return p;
}

}  // namespace es
