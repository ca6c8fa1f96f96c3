// The eq. 7 dual: analytic derivatives against finite differences, convergence, the REPS limit,
// the KL bound in the corner cases, the factored and concentrated grid paths.
#include "engine/algorithms/empowered_dual.hpp"

#include <gtest/gtest.h>

#include "engine/algorithms/empowered_dual_reference.hpp"
#include "engine/algorithms/empowered_update.hpp"
#include "engine/core/rng.hpp"
#include "engine/outcomes/outcome_grid.hpp"
#include "engine/outcomes/rbf_features.hpp"

namespace es {
namespace {

struct Problem {
  Vec R;
  Mat phi, grid_phi;
  double log_cell_volume;
};

// A sample set shaped like the reacher's: rewards of a few thousand, 2-D outcomes in a box, and
// K features drawn from its outcomes.
struct ReacherLikeSamples {
  Mat o;
  Vec R;
  RbfFeatures f;
};
ReacherLikeSamples reacher_like_samples(int N, int K, std::uint64_t seed) {
  Rng rng(seed);
  Mat o(N, 2);
  Vec R(N);
  for (int i = 0; i < N; ++i) {
    o(i, 0) = 0.3 + 0.1 * rng.normal();
    o(i, 1) = -0.2 + 0.05 * rng.normal();
    R[i] = -2000 - 800 * std::abs(rng.normal());
  }
  RbfFeatures f = RbfFeatures::choose(o, K, rng);
  return {o, R, f};
}

Problem make_problem(int N, int K, std::uint64_t seed) {
  const auto [o, R, f] = reacher_like_samples(N, K, seed);
  const OutcomeGrid g = OutcomeGrid::make(Vec::Constant(2, -0.5), Vec::Constant(2, 1.0), 32);
  return {R, f.evaluate(o), f.evaluate(g.points), g.log_cell_volume};
}

TEST(EmpoweredDual, GradientAndHessianMatchFiniteDifferences) {
  const Problem p = make_problem(40, 6, 3);
  const double beta = 50.0;
  EmpoweredDual dual(p.R, p.phi, p.grid_phi, p.log_cell_volume, 0.7, beta);
  Rng rng(9);
  const double eta = 300.0;
  const Vec mu = 40.0 * rng.normal_vector(6);
  const DualEvaluation ev = dual.evaluate(eta, mu);
  Vec x(7);
  x << eta, mu;
  auto value = [&](const Vec& y) { return dual.evaluate(y[0], y.tail(6), false).value; };
  auto grad = [&](const Vec& y) { return dual.evaluate(y[0], y.tail(6), false).gradient; };
  for (int k = 0; k < 7; ++k) {
    const double h = 1e-4 * std::max(1.0, std::abs(x[k]));
    Vec xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    const double fd = (value(xp) - value(xm)) / (2 * h);
    EXPECT_NEAR(ev.gradient[k], fd, 1e-6 * (1 + std::abs(fd))) << "gradient " << k;
    const Vec fdh = (grad(xp) - grad(xm)) / (2 * h);
    for (int l = 0; l < 7; ++l) {
      EXPECT_NEAR(ev.hessian(l, k), fdh[l], 1e-5 * (1 + std::abs(fdh[l]))) << "hessian " << l << "," << k;
    }
  }
  // The line search's value-only path is the same number, bit for bit.
  EXPECT_EQ(dual.value(eta, mu), ev.value);
  EXPECT_EQ(dual.value(2 * eta, -mu), dual.evaluate(2 * eta, -mu, false).value);
  // Symmetric and positive semi-definite: the dual is convex.
  EXPECT_LT((ev.hessian - ev.hessian.transpose()).norm(), 1e-9 * ev.hessian.norm());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat>(ev.hessian).eigenvalues().minCoeff(), -1e-9);
}

TEST(EmpoweredDual, FiniteOutcomeFormGradientMatchesFiniteDifferences) {
  Rng rng(4);
  const int N = 30, M = 4;
  Vec R(N);
  Mat phi = Mat::Zero(N, M);
  for (int i = 0; i < N; ++i) {
    R[i] = rng.normal();
    phi(i, static_cast<int>(rng.index(M))) = 1.0;
  }
  EmpoweredDual dual(R, phi, Mat::Identity(M, M), 0.0, 0.5, 0.3);
  const Vec mu = rng.normal_vector(M);
  const DualEvaluation ev = dual.evaluate(0.8, mu);
  for (int k = 0; k < M; ++k) {
    Vec mp = mu, mm = mu;
    mp[k] += 1e-6;
    mm[k] -= 1e-6;
    const double fd = (dual.evaluate(0.8, mp, false).value - dual.evaluate(0.8, mm, false).value) / 2e-6;
    EXPECT_NEAR(ev.gradient[1 + k], fd, 1e-6);
  }
}

TEST(EmpoweredDual, NewtonConvergesAndEnforcesTheKlBound) {
  const Problem p = make_problem(50, 20, 11);
  for (double beta : {10.0, 1000.0}) {
    EmpoweredDual dual(p.R, p.phi, p.grid_phi, p.log_cell_volume, 1.0, beta);
    const DualSolution s = dual.solve(dual.solve_reps_eta(-1), Vec::Zero(20));
    EXPECT_TRUE(s.converged) << "beta " << beta << " gradient " << s.gradient_norm;
    EXPECT_LT(s.gradient_norm, 1e-7);
    EXPECT_NEAR(s.weights.sum(), 1.0, 1e-12);
    // At the optimum dg/deta = 0 means KL(w || uniform) = epsilon exactly.
    EXPECT_NEAR(s.sample_kl, 1.0, 1e-6);
    // The value is the minimum: nearby points are not lower.
    for (double d : {-1e-3, 1e-3}) {
      EXPECT_GE(dual.evaluate(s.eta * (1 + d), s.mu, false).value, s.value - 1e-9 * std::abs(s.value));
    }
  }
}

TEST(EmpoweredDual, RepsDualHasTheKlBoundAtItsOptimum) {
  Rng rng(2);
  Vec R(50);
  for (int i = 0; i < 50; ++i) R[i] = 100 * rng.normal();
  for (double eps : {0.1, 0.5, 1.0}) {
    EmpoweredDual reps(R, eps);
    const DualSolution s = reps.solve(-1, Vec());
    EXPECT_NEAR(s.sample_kl, eps, 1e-8);
  }
}

TEST(EmpoweredDual, AllEqualRewardsGiveUniformWeights) {
  EmpoweredDual reps(Vec::Constant(20, -5.0), 1.0);
  const DualSolution s = reps.solve(-1, Vec());
  EXPECT_NEAR((s.weights.array() - 0.05).abs().maxCoeff(), 0.0, 1e-12);
}

TEST(EmpoweredDual, SmallBetaGivesTheRepsWeights) {
  const Problem p = make_problem(50, 10, 5);
  EmpoweredDual reps(p.R, 1.0);
  const Vec w_reps = reps.solve(-1, Vec()).weights;
  EmpoweredDual dual(p.R, p.phi, p.grid_phi, p.log_cell_volume, 1.0, 1e-3);
  const DualSolution s = dual.solve(dual.solve_reps_eta(-1), Vec::Zero(10));
  EXPECT_LT(0.5 * (s.weights - w_reps).cwiseAbs().sum(), 5e-3);  // total variation
  // ... and a large beta does not.
  EmpoweredDual strong(p.R, p.phi, p.grid_phi, p.log_cell_volume, 1.0, 1e4);
  const DualSolution t = strong.solve(strong.solve_reps_eta(-1), Vec::Zero(10));
  EXPECT_GT(0.5 * (t.weights - w_reps).cwiseAbs().sum(), 0.05);
}

TEST(EmpoweredDual, RejectsBrokenInput) {
  Vec R = Vec::Ones(5);
  R[2] = std::nan("");
  EXPECT_THROW(EmpoweredDual(R, 1.0), std::invalid_argument);
  EXPECT_THROW(EmpoweredDual(Vec::Ones(5), -1.0), std::invalid_argument);
}

// The reacher-like problem of make_problem with its grid features factored per axis.
struct FactoredProblem {
  Vec R;
  Mat phi;
  RbfFeatures features;
  OutcomeGrid grid;
};

FactoredProblem make_factored_problem(int N, int K, std::uint64_t seed, int cells = 32) {
  const auto [o, R, f] = reacher_like_samples(N, K, seed);
  OutcomeGrid g = OutcomeGrid::make((Vec(2) << -0.5, -0.6).finished(), (Vec(2) << 1.0, 0.4).finished(), cells);
  return {R, f.evaluate(o), f, g};
}

TEST(EmpoweredDual, FactoredGridGivesTheDenseGridsNumbers) {
  const FactoredProblem p = make_factored_problem(40, 6, 3);
  const GridFeatures factored = p.features.evaluate_on_grid(p.grid);
  ASSERT_TRUE(factored.factored());
  const Mat dense = p.features.evaluate(p.grid.points);
  EXPECT_LT((factored.to_dense() - dense).cwiseAbs().maxCoeff(), 1e-15);
  const EmpoweredDual a(p.R, p.phi, factored, p.grid.log_cell_volume, 0.7, 50.0);
  const EmpoweredDual b(p.R, p.phi, dense, p.grid.log_cell_volume, 0.7, 50.0);
  Rng rng(9);
  for (int trial = 0; trial < 3; ++trial) {
    const Vec mu = 40.0 * rng.normal_vector(6);
    const DualEvaluation x = a.evaluate(300.0, mu), y = b.evaluate(300.0, mu);
    EXPECT_NEAR(x.value, y.value, 1e-13 * std::abs(y.value));
    EXPECT_LT((x.gradient - y.gradient).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((x.hessian - y.hessian).cwiseAbs().maxCoeff(), 1e-10 * y.hessian.cwiseAbs().maxCoeff());
    EXPECT_LT((x.grid_density - y.grid_density).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_EQ(a.value(300.0, mu), x.value);  // the line search's path, bit for bit
  }
}

TEST(EmpoweredDual, FactoredGradientAndHessianMatchFiniteDifferences) {
  const FactoredProblem p = make_factored_problem(40, 6, 5);
  const EmpoweredDual dual(p.R, p.phi, p.features.evaluate_on_grid(p.grid), p.grid.log_cell_volume, 0.7, 50.0);
  Rng rng(11);
  Vec x(7);
  x << 300.0, 40.0 * rng.normal_vector(6);
  const DualEvaluation ev = dual.evaluate(x[0], x.tail(6));
  auto grad = [&](const Vec& y) { return dual.evaluate(y[0], y.tail(6), false).gradient; };
  for (int k = 0; k < 7; ++k) {
    const double h = 1e-4 * std::max(1.0, std::abs(x[k]));
    Vec xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    const double fd = (dual.value(xp[0], xp.tail(6)) - dual.value(xm[0], xm.tail(6))) / (2 * h);
    EXPECT_NEAR(ev.gradient[k], fd, 1e-6 * (1 + std::abs(fd))) << "gradient " << k;
    const Vec fdh = (grad(xp) - grad(xm)) / (2 * h);
    for (int l = 0; l < 7; ++l) EXPECT_NEAR(ev.hessian(l, k), fdh[l], 1e-5 * (1 + std::abs(fdh[l])));
  }
}

TEST(EmpoweredDual, AConcentratedDensityKeepsItsMomentsWhenNegligibleCellsAreSkipped) {
  // mu large enough that the grid density lives on a few cells of two separate clusters: the
  // cells 50 below the maximum exponent become zeros and the moments gather the rest.
  const FactoredProblem p = make_factored_problem(40, 6, 7, 64);
  const Mat dense = p.features.evaluate(p.grid.points);
  const EmpoweredDual fast(p.R, p.phi, p.features.evaluate_on_grid(p.grid), p.grid.log_cell_volume, 0.7, 1.0);
  const ReferenceEmpoweredDual reference(p.R, p.phi, dense, p.grid.log_cell_volume, 0.7, 1.0);
  Rng rng(13);
  for (int trial = 0; trial < 4; ++trial) {
    const Vec mu = 5e4 * rng.normal_vector(6);
    const DualEvaluation x = fast.evaluate(500.0, mu), y = reference.evaluate(500.0, mu);
    const Eigen::Index significant = (y.grid_density.array() > 1e-22 * y.grid_density.maxCoeff()).count();
    EXPECT_LT(significant, dense.rows() / 2) << "trial " << trial << ": not concentrated";
    EXPECT_NEAR(x.value, y.value, 1e-13 * std::abs(y.value));
    EXPECT_LT((x.gradient - y.gradient).cwiseAbs().maxCoeff(), 1e-11);
    // Cov_q = E_q[phi phi^T] - E_q[phi] E_q[phi]^T, both O(1): equal to their round-off.
    const Mat Hx = x.hessian.bottomRightCorner(6, 6), Hy = y.hessian.bottomRightCorner(6, 6);
    EXPECT_LT((Hx - Hy).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_GT(Hy.diagonal().maxCoeff(), 1e-9) << "trial " << trial << ": covariance at round-off";
  }
}

TEST(EmpoweredDual, AConstantTaskRewardStillMeetsTheKlBound) {
  // Both reacher costs at 0: R is constant and all of the spread eta sees comes from mu.phi.
  // With eta's bracket scaled by R's spread alone (1e-12 of |R|: 1e-20 to 1e-4 for R = 0),
  // eta stayed at a limit of it: measured with ReferenceEmpoweredDual on these problems, sample
  // KL 3.2-3.9 for epsilon 0.5 and no convergence.
  const Problem p = make_problem(50, 10, 19);
  for (double constant : {0.0, -1e6}) {
    for (double beta : {1.0, 1000.0}) {
      const Vec R = Vec::Constant(50, constant);
      const EmpoweredDual dual(R, p.phi, p.grid_phi, p.log_cell_volume, 0.5, beta);
      const DualSolution s = dual.solve(dual.solve_reps_eta(-1), Vec::Zero(10));
      EXPECT_TRUE(s.converged) << constant << " " << beta;
      EXPECT_NEAR(s.sample_kl, 0.5, 1e-9) << constant << " " << beta;
    }
  }
}

TEST(EmpoweredDual, RepsMeetsTheKlBoundForLargeRewardsWithATinySpread) {
  // a_i = R_i / eta of up to 1e10 with a spread of a few units: log mean exp(a) - E_w[a] from
  // the raw a_i loses the digits the offset takes. Measured with ReferenceEmpoweredDual: sample
  // KL off by 1e-8 at an offset of 1e6, and log N (one-hot weights) at -1e8; centred on the
  // maximum, off by 1e-13 at most.
  Rng rng(23);
  for (double offset : {0.0, 1e6, -1e8}) {
    Vec R(50);
    for (int i = 0; i < 50; ++i) R[i] = offset + 1e-2 * rng.normal();
    for (double eps : {0.1, 0.5, 2.0}) {
      const DualSolution s = EmpoweredDual(R, eps).solve(-1, Vec());
      EXPECT_TRUE(s.converged);
      EXPECT_NEAR(s.sample_kl, eps, 1e-9) << "offset " << offset << " epsilon " << eps;
    }
  }
}

TEST(EmpoweredDual, RepsWithAllEqualRewardsKeepsUniformWeightsUnderTheBound) {
  for (double r : {0.0, -5.0, 3e7}) {
    const DualSolution s = EmpoweredDual(Vec::Constant(20, r), 1.0).solve(-1, Vec());
    EXPECT_TRUE(s.converged);
    EXPECT_LT((s.weights.array() - 0.05).abs().maxCoeff(), 1e-15);
    EXPECT_LE(s.sample_kl, 1e-15);  // an inactive bound: KL 0 <= epsilon
  }
}

TEST(EmpoweredDual, ConvergedSolvesAreOnTheKlBound) {
  for (std::uint64_t seed : {31u, 37u, 41u}) {
    const FactoredProblem p = make_factored_problem(50, 20, seed, 64);
    for (double beta : {10.0, 1000.0}) {
      const DualSolution s = solve_on_grid(p.R, p.phi, p.features, p.grid, 0.5, beta, solve_reps_eta(p.R, 0.5, -1).eta);
      EXPECT_TRUE(s.converged) << seed << " " << beta;
      EXPECT_LT(s.gradient_norm, 1e-9);
      EXPECT_NEAR(s.sample_kl, 0.5, 1e-9) << seed << " " << beta;
    }
  }
}

TEST(EmpoweredDual, AWorkspaceChangesNoNumberAndServesOneDualAtATime) {
  DualWorkspace workspace;
  for (int cells : {64, 16, 64}) {  // reused across sizes
    const FactoredProblem p = make_factored_problem(50, 12, 43, cells);
    const GridFeatures grid = p.features.evaluate_on_grid(p.grid);
    const double eta0 = solve_reps_eta(p.R, 0.5, -1).eta;
    const DualSolution a =
        EmpoweredDual(p.R, p.phi, grid, p.grid.log_cell_volume, 0.5, 100.0, &workspace).solve(eta0, Vec::Zero(12));
    const DualSolution b =
        EmpoweredDual(p.R, p.phi, grid, p.grid.log_cell_volume, 0.5, 100.0).solve(eta0, Vec::Zero(12));
    EXPECT_EQ(a.value, b.value);
    EXPECT_EQ((a.weights - b.weights).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ((a.grid_density - b.grid_density).cwiseAbs().maxCoeff(), 0.0);
  }
  const FactoredProblem p = make_factored_problem(50, 12, 43);
  const EmpoweredDual first(p.R, p.phi, p.features.evaluate_on_grid(p.grid), 0.0, 0.5, 1.0, &workspace);
  EXPECT_THROW(EmpoweredDual(p.R, p.phi, p.features.evaluate_on_grid(p.grid), 0.0, 0.5, 1.0, &workspace),
               std::logic_error);
}

}  // namespace
}  // namespace es
