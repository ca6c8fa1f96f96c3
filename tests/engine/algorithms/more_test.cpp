// MORE: the quadratic model, the closed-form step for indefinite curvature, and the bounds of
// every update in the reacher's dimensions.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/algorithms/bayesian_regression.hpp"
#include "engine/algorithms/more_model.hpp"
#include "engine/algorithms/more_update.hpp"
#include "engine/core/error.hpp"
#include "tests/engine/box_space.hpp"

namespace es {
namespace {

Mat random_orthonormal(Eigen::Index D, Eigen::Index k, Rng& rng) {
  Mat W(D, k);
  for (Eigen::Index j = 0; j < k; ++j) W.col(j) = rng.normal_vector(D);
  const Eigen::HouseholderQR<Mat> qr(W);
  return qr.householderQ() * Mat::Identity(D, k);
}

Vec quadratic(const Mat& z, const Mat& A, const Vec& r) {
  return (z * A).cwiseProduct(z).rowwise().sum() + z * r;
}

// The k eigenvectors of A with the largest |eigenvalue| and those eigenvalues.
struct Top {
  Mat U;
  Vec lambda;
};
Top top(const Mat& A, Eigen::Index k) {
  const Eigen::SelfAdjointEigenSolver<Mat> eig(A);
  std::vector<Eigen::Index> order(static_cast<std::size_t>(A.rows()));
  for (Eigen::Index i = 0; i < A.rows(); ++i) order[static_cast<std::size_t>(i)] = i;
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return std::abs(eig.eigenvalues()[a]) > std::abs(eig.eigenvalues()[b]);
  });
  Top t{Mat(A.rows(), k), Vec(k)};
  for (Eigen::Index j = 0; j < k; ++j) {
    t.U.col(j) = eig.eigenvectors().col(order[static_cast<std::size_t>(j)]);
    t.lambda[j] = eig.eigenvalues()[order[static_cast<std::size_t>(j)]];
  }
  return t;
}

// 1 for the same k-dimensional subspace, k/D on average for a random one.
double subspace_overlap(const Mat& U, const Mat& V) {
  return (U.transpose() * V).squaredNorm() / static_cast<double>(U.cols());
}

double r_squared(const QuadraticModel& m, const Mat& z, const Vec& y) {
  const Vec pred = quadratic(z, m.A, m.r).array() + m.c;
  return 1.0 - (y - pred).squaredNorm() / (y.array() - y.mean()).square().sum();
}

// A pool like the reacher's, in the coordinates whitened by the current policy: 8 batches of 50,
// the older ones drawn from wider policies with drifting means.
Mat reacher_like_pool(Rng& rng, Eigen::Index D) {
  Mat z(400, D);
  for (int batch = 0; batch < 8; ++batch) {
    const Vec mean = 0.1 * batch * rng.normal_vector(D);
    const double scale = std::pow(1.15, batch);
    for (int k = 0; k < 50; ++k) z.row(batch * 50 + k) = (mean + scale * rng.normal_vector(D)).transpose();
  }
  return z;
}

TEST(MoreModel, SubspaceFitRecoversTheCurvatureThatTheRidgeFitMisses) {
  // 30-D, three dominant curved directions plus a weak isotropic bowl: 496 coefficients for a
  // full quadratic, 400 samples.
  const Eigen::Index D = 30;
  Rng rng(11);
  const Mat Q = random_orthonormal(D, 3, rng);
  const Mat A = -(Q * Vec::LinSpaced(3, 4.0, 1.0).asDiagonal() * Q.transpose()) - 0.02 * Mat::Identity(D, D);
  const Vec r = rng.normal_vector(D) / std::sqrt(static_cast<double>(D));
  const Mat z = reacher_like_pool(rng, D);
  Vec y = quadratic(z, A, r);
  const double sd = std::sqrt((y.array() - y.mean()).square().mean());
  for (Eigen::Index i = 0; i < y.size(); ++i) y[i] += 0.1 * sd * rng.normal();
  Mat z_test(500, D);
  for (int i = 0; i < 500; ++i) z_test.row(i) = rng.normal_vector(D).transpose();  // the current policy
  const Vec y_test = quadratic(z_test, A, r);

  const QuadraticModel ridge = fit_quadratic(z, y, 1e-4);
  const QuadraticModel sub = fit_quadratic_subspace(z, y, 5);
  ASSERT_TRUE(ridge.ok);
  ASSERT_TRUE(sub.ok);
  EXPECT_EQ(sub.subspace_dim, 5);
  const Top truth = top(A, 3), fit_sub = top(sub.A, 3), fit_ridge = top(ridge.A, 3);
  const double err_sub = (sub.A - A).norm() / A.norm(), err_ridge = (ridge.A - A).norm() / A.norm();
  // Directions: the three curved directions are found (a random 3-D subspace would give 0.1).
  EXPECT_GT(subspace_overlap(truth.U, fit_sub.U), 0.9);
  EXPECT_LT(subspace_overlap(truth.U, fit_ridge.U), 0.75);
  // Magnitudes: the three curvatures within 15%, and no spurious positive curvature.
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(fit_sub.lambda[j] / truth.lambda[j], 1.0, 0.15) << j;
  const double max_sub = Eigen::SelfAdjointEigenSolver<Mat>(sub.A).eigenvalues().maxCoeff();
  const double max_ridge = Eigen::SelfAdjointEigenSolver<Mat>(ridge.A).eigenvalues().maxCoeff();
  EXPECT_LT(max_sub, 0.1);
  EXPECT_GT(max_ridge, 0.5);  // the ridge's curvature: of both signs, as large as the true one
  EXPECT_LT(err_sub, 0.3);
  EXPECT_GT(err_ridge, 2.5 * err_sub);
  // And it predicts the rewards of the current policy's samples.
  EXPECT_GT(r_squared(sub, z_test, y_test), 0.9);
  EXPECT_LT(r_squared(ridge, z_test, y_test), 0.6);
}

TEST(MoreModel, FullBayesianFitIsExactOnANoiselessQuadratic) {
  Rng rng(3);
  Mat A(3, 3);
  A << -2.0, 0.4, 0.1, 0.4, -1.0, -0.3, 0.1, -0.3, 0.5;  // indefinite: kept as it is
  const Vec r = (Vec(3) << 0.5, -1.0, 0.2).finished();
  Mat z(200, 3);
  for (int i = 0; i < 200; ++i) z.row(i) = rng.normal_vector(3).transpose();
  const Vec y = quadratic(z, A, r).array() + 7.0;
  const QuadraticModel m = fit_quadratic_subspace(z, y, 5);  // d >= D: the full quadratic
  ASSERT_TRUE(m.ok);
  EXPECT_EQ(m.subspace_dim, 3);
  EXPECT_LT((m.A - A).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((m.r - r).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(m.c, 7.0, 1e-6);
}

TEST(MoreModel, SubspaceShrinksSoThatCoefficientsNeverOutnumberSamples) {
  Rng rng(4);
  Mat z(40, 30);
  for (int i = 0; i < 40; ++i) z.row(i) = rng.normal_vector(30).transpose();
  const Vec y = z.col(0).array().square() + z.col(1).array();
  // 1 + 30 + d(d+1)/2 <= 40: d = 3.
  EXPECT_EQ(fit_quadratic_subspace(z, y, 5).subspace_dim, 3);
  const QuadraticModel linear = fit_quadratic_subspace(z.topRows(20), y.head(20), 5);
  EXPECT_EQ(linear.subspace_dim, 0);
  EXPECT_EQ(linear.A.norm(), 0.0);
}

// log N(t | 0, I/beta + Phi Phi^T/alpha) in the n - 1 dimensions orthogonal to the constant
// (the flat prior on the intercept), by a dense Cholesky factorisation.
double direct_log_evidence(const Mat& Phi, const Vec& t, double alpha, double beta) {
  const Eigen::Index n = t.size();
  Mat basis(n, n);
  basis.col(0).setConstant(1.0);
  basis.rightCols(n - 1).setIdentity();
  const Eigen::HouseholderQR<Mat> qr(basis);
  const Mat H = (qr.householderQ() * Mat::Identity(n, n)).rightCols(n - 1);
  const Mat P = H.transpose() * Phi;
  const Vec u = H.transpose() * t;
  Mat C = Mat::Identity(n - 1, n - 1) / beta + P * P.transpose() / alpha;
  const Eigen::LLT<Mat> llt(C);
  const Mat Lc = llt.matrixL();
  const double log_det = 2.0 * Lc.diagonal().array().log().sum();
  return -0.5 * (u.dot(llt.solve(u)) + log_det + static_cast<double>(n - 1) * std::log(2.0 * std::numbers::pi));
}

TEST(BayesianRegression, MaximisesTheEvidenceItReports) {
  Rng rng(8);
  Mat Phi(60, 4);
  for (int i = 0; i < 60; ++i) Phi.row(i) = rng.normal_vector(4).transpose();
  const Vec w = (Vec(4) << 1.0, -0.5, 0.25, 0.0).finished();
  Vec t = (Phi * w).array() + 3.0;
  for (int i = 0; i < 60; ++i) t[i] += 0.3 * rng.normal();
  const BayesianRegression fit = bayesian_linear_regression(Phi, t);
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR(fit.log_evidence, direct_log_evidence(Phi, t, fit.alpha, fit.beta), 1e-8);
  // A stationary point of the evidence in both precisions.
  for (double f : {0.9, 1.1}) {
    EXPECT_LT(direct_log_evidence(Phi, t, fit.alpha * f, fit.beta), fit.log_evidence);
    EXPECT_LT(direct_log_evidence(Phi, t, fit.alpha, fit.beta * f), fit.log_evidence);
  }
  EXPECT_LT((fit.w - w).norm(), 0.15);
  EXPECT_NEAR(fit.intercept, 3.0, 0.15);
  EXPECT_NEAR(1.0 / std::sqrt(fit.beta), 0.3, 0.08);
  // Constant targets: no weights, no failure.
  const BayesianRegression flat = bayesian_linear_regression(Phi, Vec::Constant(60, 2.0));
  EXPECT_TRUE(flat.ok);
  EXPECT_EQ(flat.w.norm(), 0.0);
  EXPECT_EQ(flat.intercept, 2.0);
}

double whitened_kl(const MoreStep& s) {
  const auto D = static_cast<double>(s.mean.size());
  const Eigen::LLT<Mat> llt(s.cov);
  const double log_det = 2.0 * Mat(llt.matrixL()).diagonal().array().log().sum();
  return 0.5 * (s.cov.trace() + s.mean.squaredNorm() - D - log_det);
}

double whitened_entropy(const Mat& cov) {
  const auto D = static_cast<double>(cov.rows());
  const Eigen::LLT<Mat> llt(cov);
  return 0.5 * (D * std::log(2.0 * std::numbers::pi * std::numbers::e)) +
         Mat(llt.matrixL()).diagonal().array().log().sum();
}

TEST(MoreStep, IndefiniteCurvatureIsUsedAsItIsWithEtaAboveTwiceItsLargestEigenvalue) {
  Rng rng(2);
  const Mat V = random_orthonormal(4, 4, rng);
  const Vec lambda = (Vec(4) << -2.0, -0.1, 0.0, 0.5).finished();
  const Mat A = V * lambda.asDiagonal() * V.transpose();
  const Vec r = (Vec(4) << 0.3, -0.2, 0.1, 0.4).finished();
  const double epsilon = 0.3;
  const MoreStep s = more_step(A, r, epsilon, -100.0);  // entropy target far below
  ASSERT_TRUE(s.ok);
  EXPECT_GT(s.eta, 2.0 * 0.5);
  EXPECT_EQ(s.omega, 0.0);
  // The closed form with the fitted A, not a clipped one.
  const Mat F = (s.eta * Mat::Identity(4, 4) - 2.0 * A).inverse();
  EXPECT_LT((s.cov - (s.eta + s.omega) * F).norm(), 1e-10);
  EXPECT_LT((s.mean - F * r).norm(), 1e-10);
  // It widens along the positive curvature and narrows along the negative one.
  EXPECT_GT(V.col(3).dot(s.cov * V.col(3)), 1.0);
  EXPECT_LT(V.col(0).dot(s.cov * V.col(0)), 1.0);
  EXPECT_NEAR(s.kl, epsilon, 1e-9);
  EXPECT_NEAR(whitened_kl(s), epsilon, 1e-9);

  // A clipped A (positive part set to ~0) is a different, narrower step.
  const Mat A_clipped = V * lambda.cwiseMin(-1e-6).asDiagonal() * V.transpose();
  const MoreStep c = more_step(A_clipped, r, epsilon, -100.0);
  EXPECT_LT(V.col(3).dot(c.cov * V.col(3)), V.col(3).dot(s.cov * V.col(3)) - 0.05);
}

TEST(MoreStep, EntropyTargetAboveTheKlSolutionIsMetWithEquality) {
  const Mat A = Vec::LinSpaced(5, -3.0, -0.5).asDiagonal();
  const Vec r = Vec::Constant(5, 0.2);
  const MoreStep free = more_step(A, r, 0.5, -100.0);
  ASSERT_TRUE(free.ok);
  const double target = free.entropy + 0.4;  // less shrinking than the KL bound alone allows
  const MoreStep s = more_step(A, r, 0.5, target);
  ASSERT_TRUE(s.ok);
  EXPECT_TRUE(s.entropy_reached);
  EXPECT_GT(s.omega, 0.0);
  EXPECT_NEAR(whitened_entropy(s.cov), target, 1e-8);
  EXPECT_GE(s.entropy, target);
  EXPECT_LE(whitened_kl(s), 0.5 * (1 + 1e-9));
  EXPECT_LT((s.cov - (s.eta + s.omega) * (s.eta * Mat::Identity(5, 5) - 2.0 * A).inverse()).norm(), 1e-10);
}

// A box wide enough for every sample of these runs.
OutcomeSpace wide_box(int dim) {
  return testing::box_space(dim, 1e3);
}

struct RunRecord {
  std::vector<Vec> means;
  std::vector<Mat> covs;
  int binding = 0;  // updates with omega > 0
};

// 30-D, a saddle: curved down in most directions, up in two. N = 50 samples, pool 400.
RunRecord run_on_saddle(MoreUpdate& more, const UpdateSettings& s, int iterations, std::uint64_t seed) {
  const Eigen::Index D = 30;
  Rng task_rng(99);
  const Mat Q = random_orthonormal(D, D, task_rng);
  Vec curvature = -Vec::LinSpaced(D, 3.0, 0.1);
  curvature[D - 1] = curvature[D - 2] = 0.05;
  const Mat A = Q * curvature.asDiagonal() * Q.transpose();
  const Vec optimum = task_rng.normal_vector(D);
  Gaussian pi(Vec::Zero(D), Mat::Identity(D, D) * 4.0);
  Rng rng(seed);
  const OutcomeSpace space = wide_box(static_cast<int>(D));
  RunRecord rec;
  for (int it = 0; it < iterations; ++it) {
    const Mat theta = pi.sample(rng, 50);
    const Mat centred = theta.rowwise() - optimum.transpose();
    const Vec R = 100.0 * (centred * A).cwiseProduct(centred).rowwise().sum();
    UpdateInput in{pi, theta, R, theta, space, rng};
    UpdateReport report;
    const double H_old = pi.entropy();
    const Gaussian next = more.update(in, s, report);
    EXPECT_FALSE(report.fallback) << it << ": " << (report.warnings.empty() ? "" : report.warnings.front());
    EXPECT_TRUE(report.warnings.empty()) << it;
    EXPECT_LE(next.kl_to(pi), s.epsilon * (1 + 1e-6)) << it;
    EXPECT_NEAR(report.kl, next.kl_to(pi), 1e-9) << it;
    const double H_target = s.more_gamma * (H_old - s.more_h0) + s.more_h0;
    EXPECT_GE(next.entropy(), H_target - 1e-6) << it;
    EXPECT_NEAR(report.entropy_target, H_target, 1e-12);
    if (report.omega > 0) {
      ++rec.binding;
      EXPECT_NEAR(next.entropy(), H_target, 1e-6) << it;  // binding: met with equality
    }
    rec.means.push_back(next.mean());
    rec.covs.push_back(next.cov());
    pi = next;
  }
  return rec;
}

TEST(More, EveryUpdateKeepsTheKlAndTheEntropyBoundIn30Dimensions) {
  UpdateSettings s;
  s.epsilon = 0.5;
  MoreUpdate kl_driven;
  const RunRecord a = run_on_saddle(kl_driven, s, 25, 1);  // schedule 0.99, -150: the KL bound drives
  EXPECT_EQ(a.binding, 0);
  s.more_gamma = 0.999;
  MoreUpdate entropy_driven;
  const RunRecord b = run_on_saddle(entropy_driven, s, 25, 1);  // a slow schedule binds
  EXPECT_GE(b.binding, 20);
}

TEST(More, RealisedBoundsHoldForAnIllConditionedPolicy) {
  // Long runs end with covariances whose condition number is past 1e12; there the parameter-space
  // covariance rounds the whitened step by 1e-6-1e-4 of the bounds unless the step is re-aimed.
  const Eigen::Index D = 18;
  Rng rng(21);
  const Mat Q = random_orthonormal(D, D, rng);
  const Vec spectrum = Eigen::pow(10.0, Vec::LinSpaced(D, 0.0, -14.0).array());
  Gaussian pi(rng.normal_vector(D), symmetrized(Q * spectrum.asDiagonal() * Q.transpose()));
  const OutcomeSpace space = wide_box(static_cast<int>(D));
  UpdateSettings s;
  s.epsilon = 0.3;
  s.more_gamma = 0.999;  // the schedule binds, as on table tennis
  MoreUpdate more;
  for (int it = 0; it < 8; ++it) {
    const Mat theta = pi.sample(rng, 50);
    const Mat z =
        (pi.chol().triangularView<Eigen::Lower>().solve((theta.rowwise() - pi.mean().transpose()).transpose()))
            .transpose();
    const Vec R = -z.rowwise().squaredNorm() + z.col(0) - 3.0 * z.col(1).array().square().matrix();
    UpdateInput in{pi, theta, R, theta, space, rng};
    UpdateReport report;
    const double H_target = s.more_gamma * (pi.entropy() - s.more_h0) + s.more_h0;
    const Gaussian next = more.update(in, s, report);
    ASSERT_FALSE(report.fallback) << it;
    EXPECT_TRUE(report.warnings.empty()) << it << ": " << (report.warnings.empty() ? "" : report.warnings.front());
    EXPECT_LE(next.kl_to(pi), s.epsilon * (1 + 1e-8)) << it;
    EXPECT_GE(next.entropy(), H_target - 1e-8 * std::abs(H_target)) << it;
    pi = next;
  }
}

TEST(More, SameSeedSameNumbersAndARestoredPoolContinuesExactly) {
  UpdateSettings s;
  s.epsilon = 0.5;
  MoreUpdate first, second;
  const RunRecord a = run_on_saddle(first, s, 12, 7);
  const RunRecord b = run_on_saddle(second, s, 12, 7);
  for (std::size_t i = 0; i < a.means.size(); ++i) {
    EXPECT_EQ(a.means[i], b.means[i]) << i;
    EXPECT_EQ(a.covs[i], b.covs[i]) << i;
  }
  // The pool is the whole state: a restored copy gives the same next update.
  MoreUpdate restored;
  restored.restore(first.state());
  const Gaussian pi(a.means.back(), a.covs.back());
  Rng rng_a(5), rng_b(5);
  const Mat theta = pi.sample(rng_a, 50);
  pi.sample(rng_b, 50);
  const Vec R = -theta.rowwise().squaredNorm();
  const OutcomeSpace space = wide_box(30);
  UpdateReport ra, rb;
  const Gaussian na = first.update(UpdateInput{pi, theta, R, theta, space, rng_a}, s, ra);
  const Gaussian nb = restored.update(UpdateInput{pi, theta, R, theta, space, rng_b}, s, rb);
  EXPECT_EQ(na.mean(), nb.mean());
  EXPECT_EQ(na.cov(), nb.cov());
}

TEST(More, RejectsAnUnknownModel) {
  MoreUpdate more;
  UpdateSettings s;
  s.more_model = "cubic";
  const Gaussian pi(Vec::Zero(2), Mat::Identity(2, 2));
  Rng rng(1);
  const Mat theta = pi.sample(rng, 10);
  const Vec R = theta.col(0);
  const OutcomeSpace space = wide_box(2);
  UpdateReport report;
  EXPECT_THROW(more.update(UpdateInput{pi, theta, R, theta, space, rng}, s, report), InputError);
}

}  // namespace
}  // namespace es
