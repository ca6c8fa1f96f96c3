// Weighted ML in the old policy's whitened frame: what a rank-deficient estimate gets in its
// missing directions, the variance floor, and a collapsed policy the plain estimate breaks on.
#include "engine/policy/weighted_ml.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "engine/algorithms/reps_update.hpp"

namespace es {
namespace {

// KL(N(m, A) || N(0, I)) for a whitened estimate: 1/2 [tr A - D - log det A + |m|^2].
double whitened_kl(const Vec& m, const Mat& A) {
  return 0.5 * (A.trace() - static_cast<double>(A.rows()) - std::log(A.determinant()) + m.squaredNorm());
}

// A correlated old policy q in 3-D, given by its factor.
Gaussian old_policy() {
  Mat L(3, 3);
  L << 2.0, 0.0, 0.0,  //
      -1.0, 3.0, 0.0,  //
      0.5, 0.25, 0.5;
  return Gaussian::from_cholesky(Vec((Vec(3) << 1.0, -2.0, 0.5).finished()), L);
}

TEST(WeightedMlWhitened, MissingDirectionsKeepTheOldPolicysVariance) {
  const Gaussian q = old_policy();
  // Whitened samples z (theta = mu_q + L_q z): three weighted ones in the plane z_3 = 0, two
  // more with zero weight off it. Weights 1, 1, 2 on z = (0,0,0), (1,0,0), (0,1,0):
  //   m = (1 (1,0) + 2 (0,1)) / 4 = (0.25, 0.5),  Z = (16 - 6) / 4 = 2.5,
  //   sum w (z - m)(z - m)^T = [[0.75, -0.5], [-0.5, 1.0]]  ->  A_2 = [[0.3, -0.2], [-0.2, 0.4]].
  // z_3 is spanned by no weighted sample: it keeps q's variance, whitened eigenvalue 1.
  Mat z(5, 3);
  z << 0, 0, 0,  //
      1, 0, 0,   //
      0, 1, 0,   //
      0.3, -0.7, 2.0, -1.1, 0.4, -1.5;
  Vec w(5);
  w << 1, 1, 2, 0, 0;
  const Mat theta = (z * q.chol().transpose()).rowwise() + q.mean().transpose();

  auto r = weighted_ml(theta, w, q);
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(r->repaired);
  EXPECT_EQ(r->missing_directions, 1);
  Mat A(3, 3);
  A << 0.3, -0.2, 0.0,  //
      -0.2, 0.4, 0.0,   //
      0.0, 0.0, 1.0;
  const Vec m = (Vec(3) << 0.25, 0.5, 0.0).finished();
  const Mat& Lq = q.chol();
  const Mat expected_cov = Lq * A * Lq.transpose();
  EXPECT_LT((r->policy.mean() - (q.mean() + Lq * m)).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((r->policy.cov() - expected_cov).cwiseAbs().maxCoeff(), 1e-13);
  // The missing direction adds nothing to the KL: it is the 2-D estimate's, 0.769...
  const double kl = 0.5 * (0.3 + 0.4 - 2.0 - std::log(0.08) + 0.3125);
  EXPECT_NEAR(whitened_kl(m, A), kl, 1e-14);
  EXPECT_NEAR(r->policy.kl_to(q), kl, 1e-12);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat>(r->policy.cov()).eigenvalues().minCoeff(), 0.0);

  // The plain estimate lifts the same direction to 1e-10 of its largest variance: a policy
  // 1e10 times narrower than q there, for which the KL is far beyond any bound.
  auto plain = weighted_ml(theta, w);
  ASSERT_TRUE(plain.has_value());
  EXPECT_TRUE(plain->repaired);
  EXPECT_GT(plain->policy.kl_to(q), 5.0);
}

TEST(WeightedMlWhitened, AgreesWithThePlainEstimateWhenItIsWellPosed) {
  const Gaussian q = old_policy();
  Rng rng(7);
  const Mat theta = q.sample(rng, 40);
  Vec w(40);
  for (int i = 0; i < 40; ++i) w[i] = std::exp(-0.1 * i);
  auto whitened = weighted_ml(theta, w, q);
  auto plain = weighted_ml(theta, w);
  ASSERT_TRUE(whitened && plain);
  EXPECT_FALSE(whitened->repaired);
  EXPECT_EQ(whitened->missing_directions, 0);
  EXPECT_LT((whitened->policy.mean() - plain->policy.mean()).norm(), 1e-12);
  EXPECT_LT((whitened->policy.cov() - plain->policy.cov()).norm(), 1e-12 * plain->policy.cov().norm());
  EXPECT_NEAR(whitened->effective_sample_size, plain->effective_sample_size, 1e-12);
}

// A policy collapsed in some directions, as REPS leaves one after tens of iterations: variances
// from 1e2 down to 1e-22 in rotated directions (condition number 1e24, beyond double's 1e16).
Gaussian collapsed_policy(int D) {
  Rng rng(3);
  Mat G(D, D);
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) G(i, j) = rng.normal();
  const Mat Q = Eigen::HouseholderQR<Mat>(G).householderQ();
  Vec lambda(D);
  for (int i = 0; i < D; ++i) lambda[i] = std::pow(10.0, 2.0 - 24.0 * i / (D - 1));
  // Its factor, from the QR of (Q diag(sqrt lambda))^T: R^T R = Q diag(lambda) Q^T.
  const Mat B = (Q * lambda.cwiseSqrt().asDiagonal()).transpose();
  Eigen::HouseholderQR<Mat> qr(B);
  Mat L = Mat(qr.matrixQR().triangularView<Eigen::Upper>()).transpose();
  for (int i = 0; i < D; ++i)
    if (L(i, i) < 0) L.col(i) *= -1;
  return Gaussian::from_cholesky(Vec::Constant(D, 150.0), L);
}

TEST(WeightedMlWhitened, ACollapsedPolicyGetsItsExactEstimate) {
  const int D = 30, N = 50;
  const Gaussian q = collapsed_policy(D);
  Rng rng(11);
  const Mat z = [&] {
    Mat out(N, D);
    for (int i = 0; i < N; ++i) out.row(i) = rng.normal_vector(D).transpose();
    return out;
  }();
  const Mat theta = (z * q.chol().transpose()).rowwise() + q.mean().transpose();
  Vec w(N);
  for (int i = 0; i < N; ++i) w[i] = std::exp(-0.08 * i);  // ESS ~ 23, as the reacher's updates

  // What the estimate is, from the standard-normal draws themselves.
  const double sum_w = w.sum();
  const Vec m = z.transpose() * w / sum_w;
  const Mat c = z.rowwise() - m.transpose();
  const Mat A = c.transpose() * w.asDiagonal() * c / ((sum_w * sum_w - w.squaredNorm()) / sum_w);
  const double kl = whitened_kl(m, A);
  ASSERT_GT(kl, 1.0);
  ASSERT_LT(kl, 30.0);

  auto r = weighted_ml(theta, w, q);
  ASSERT_TRUE(r.has_value());
  EXPECT_FALSE(r->repaired);
  EXPECT_NEAR(r->policy.kl_to(q), kl, 1e-4 * kl);
  EXPECT_TRUE(r->policy.chol().allFinite());
  EXPECT_TRUE((r->policy.chol().diagonal().array() > 0).all());

  // The plain estimate cannot factor this covariance: it lifts the small directions to 1e-10
  // of the largest, and the next policy is millions of nats away from q (the soak's blow-ups).
  auto plain = weighted_ml(theta, w);
  ASSERT_TRUE(plain.has_value());
  EXPECT_TRUE(plain->repaired);
  EXPECT_GT(plain->policy.kl_to(q), 1e6);
}

TEST(WeightedMlWhitened, TheFloorAddsItsCovarianceAndBoundsTheKlIncrease) {
  const int D = 30, N = 50;
  const Gaussian q = collapsed_policy(D);
  // A floor F = 1e-24 I, below q's smallest variance (1e-22), as q is when it came from floored updates.
  const Mat floor_chol = 1e-12 * Mat::Identity(D, D);
  Rng rng(5);
  const Mat theta = q.sample(rng, N);
  Vec w(N);
  for (int i = 0; i < N; ++i) w[i] = std::exp(-0.08 * i);
  auto bare = weighted_ml(theta, w, q);
  auto floored = weighted_ml(theta, w, q, &floor_chol);
  ASSERT_TRUE(bare && floored);
  EXPECT_FALSE(floored->repaired);
  // Sigma_new = Sigma_wml + F, compared in q's whitened frame (where the collapsed directions
  // are resolved): A_floored = A_bare + F_w, F_w = L_q^-1 F L_q^-T.
  const auto Lq = q.chol().triangularView<Eigen::Lower>();
  auto whitened = [&](const Gaussian& g) {
    const Mat half = Lq.solve(g.chol());
    return Mat(half * half.transpose());
  };
  const Mat Fw_half = Lq.solve(floor_chol);
  const Mat Fw = Fw_half * Fw_half.transpose();
  ASSERT_GT(Fw.trace(), 1e-3);  // the floor is felt in q's small directions
  const Mat A = whitened(bare->policy);
  EXPECT_LT((whitened(floored->policy) - A - Fw).cwiseAbs().maxCoeff(), 1e-7 * A.cwiseAbs().maxCoeff());
  // KL(est + F || q) - KL(est || q) = 1/2 [tr F_w - log det(I + A^-1 F_w)] <= 1/2 tr F_w; it is
  // negative where the floor lifts directions the estimate shrank (small eigenvalues of A).
  const double change = 0.5 * (Fw.trace() - std::log((Mat::Identity(D, D) + A.inverse() * Fw).determinant()));
  EXPECT_NEAR(floored->policy.kl_to(q) - bare->policy.kl_to(q), change, 1e-6);
  EXPECT_LE(floored->policy.kl_to(q), bare->policy.kl_to(q) + 0.5 * Fw.trace() + 1e-9);
  EXPECT_EQ(floored->policy.mean(), bare->policy.mean());
}

// REPS on a quadratic reward with its optimum at 100 (the reacher's DMP weights are of that
// size) in 30 dimensions from 50 samples: each update shrinks the policy by a factor it does
// not take back, until its spread is below the round-off of its mean and the samples it draws
// are no longer the Gaussian the update assumes. With the floor the run settles at it.
struct LongRun {
  double max_kl = 0, min_entropy = 1e300;
  int repairs = 0;
  bool finite = true;
};

LongRun long_reps_run(double variance_floor, int iterations) {
  const int D = 30, N = 50;
  const Gaussian initial(Vec::Constant(D, 90.0), 25.0 * Mat::Identity(D, D));
  Gaussian pi = initial;
  UpdateSettings s;
  s.epsilon = 0.5;
  s.variance_floor = variance_floor;
  OutcomeSpace space;
  space.dim = 1;
  space.lo = Vec::Constant(1, -1e9);
  space.hi = Vec::Constant(1, 1e9);
  RepsUpdate reps;
  Rng rng(21);
  LongRun run;
  for (int it = 0; it < iterations; ++it) {
    const Mat theta = pi.sample(rng, N);
    const Vec R = -(theta.rowwise() - Vec::Constant(D, 100.0).transpose()).rowwise().squaredNorm();
    const Mat outcomes = theta.leftCols(1);
    UpdateInput in{pi, theta, R, outcomes, space, rng, &initial};
    UpdateReport report;
    pi = reps.update(in, s, report);
    run.max_kl = std::max(run.max_kl, report.kl);
    run.min_entropy = std::min(run.min_entropy, pi.entropy());
    run.repairs += report.missing_directions > 0;
    run.finite = run.finite && std::isfinite(report.kl) && pi.chol().allFinite() && pi.mean().allFinite();
  }
  return run;
}

TEST(WeightedMlWhitened, TheFloorKeepsALongRepsRunOnItsBound) {
  const double kappa = 1e-12;
  const LongRun floored = long_reps_run(kappa, 400);
  EXPECT_TRUE(floored.finite);
  EXPECT_EQ(floored.repairs, 0);
  EXPECT_LT(floored.max_kl, 50 * 0.5);
  // Entropy stays above that of the floor itself, kappa * Sigma_0.
  const double floor_entropy = Gaussian(Vec::Zero(30), kappa * 25.0 * Mat::Identity(30, 30)).entropy();
  EXPECT_GT(floored.min_entropy, floor_entropy);
  // Without it the same run collapses past the floor and its realised KL leaves every bound.
  const LongRun bare = long_reps_run(0.0, 400);
  EXPECT_LT(bare.min_entropy, floor_entropy);
  EXPECT_GT(bare.max_kl, 50 * 0.5);
}

// Fewer weighted samples than parameters (4 in 6-D, the rest weightless): the estimate is repaired
// in its 3 unspanned directions, stays positive definite, and the KL projection then puts it on
// the bound; a one-hot weight vector leaves the policy as it was.
TEST(WeightedMlWhitened, ARepairedEstimateIsProjectedOntoTheKlBound) {
  const int D = 6, N = 10;
  const Gaussian q(Vec::Constant(D, 3.0), 4.0 * Mat::Identity(D, D));
  Rng rng(17);
  const Mat theta = q.sample(rng, N);
  Vec w = Vec::Zero(N);
  w.head(4) << 1.0, 0.5, 0.25, 2.0;
  OutcomeSpace space;
  space.dim = 1;
  space.lo = Vec::Constant(1, -1e9);
  space.hi = Vec::Constant(1, 1e9);
  const Vec R = Vec::Zero(N);
  const Mat outcomes = theta.leftCols(1);
  UpdateInput in{q, theta, R, outcomes, space, rng};
  UpdateSettings s;
  s.epsilon = 0.1;
  s.wml_regularization = WmlRegularization::kKlProjection;
  UpdateReport report;
  const Gaussian pi = fit_weighted_policy(in, s, w, report);
  EXPECT_FALSE(report.fallback);
  EXPECT_EQ(report.missing_directions, D - 3);  // 4 samples span a 3-D affine subspace
  ASSERT_GT(report.wml_kl, s.epsilon);          // the estimate itself is off the bound ...
  EXPECT_LT(report.step, 1.0);
  EXPECT_NEAR(report.kl, s.epsilon, 1e-6);  // ... and the projection puts it back on it
  EXPECT_NEAR(pi.kl_to(q), report.kl, 1e-9);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat>(pi.cov()).eigenvalues().minCoeff(), 0.0);

  Vec one_hot = Vec::Zero(N);
  one_hot[3] = 1.0;
  UpdateReport degenerate;
  const Gaussian kept = fit_weighted_policy(in, s, one_hot, degenerate);
  EXPECT_TRUE(degenerate.fallback);
  EXPECT_EQ(degenerate.kl, 0.0);
  EXPECT_EQ(kept.mean(), q.mean());
  EXPECT_EQ(kept.chol(), q.chol());
}

TEST(WeightedMlWhitened, RejectsDegenerateInput) {
  const Gaussian q = old_policy();
  Rng rng(1);
  const Mat theta = q.sample(rng, 5);
  Vec one_hot = Vec::Zero(5);
  one_hot[2] = 1;
  EXPECT_FALSE(weighted_ml(theta, one_hot, q).has_value());
  EXPECT_FALSE(weighted_ml(theta.leftCols(2), Vec::Ones(5), q).has_value());
  Vec nan = Vec::Ones(5);
  nan[1] = std::nan("");
  EXPECT_FALSE(weighted_ml(theta, nan, q).has_value());
}

}  // namespace
}  // namespace es
