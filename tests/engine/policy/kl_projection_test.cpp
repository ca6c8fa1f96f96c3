// Keeping a weighted-ML estimate near the old policy: the KL projection and the contraction bound.
#include "engine/policy/kl_projection.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "engine/algorithms/reps_update.hpp"
#include "engine/policy/weighted_ml.hpp"

namespace es {
namespace {

// A rank-deficient estimate like the reacher's: 12 effective samples in 30 dimensions.
Gaussian rank_deficient_estimate(const Gaussian& old, Rng& rng) {
  const Mat theta = old.sample(rng, 12);
  Vec w = Vec::Ones(12);
  w[0] = 3.0;
  return weighted_ml(theta, w).value().policy;
}

Gaussian wide_old_policy(int D) {
  Mat A = Mat::Identity(D, D);
  for (int i = 0; i < D; ++i) A(i, i) = 1.0 + 0.1 * i;
  A(0, 1) = A(1, 0) = 0.3;
  return Gaussian(Vec::LinSpaced(D, -1, 1), A);
}

TEST(KlProjection, LandsOnTheBoundWhenTheEstimateLeftIt) {
  const Gaussian old = wide_old_policy(30);
  Rng rng(3);
  const Gaussian estimate = rank_deficient_estimate(old, rng);
  ASSERT_GT(estimate.kl_to(old), 10.0);  // the reacher's situation
  for (double epsilon : {0.1, 1.0, 3.0}) {
    const KlProjection p = project_onto_kl_bound(estimate, old, epsilon);
    // The scalar KL along the line (whitened eigenvalues) agrees with the Gaussian's own KL.
    EXPECT_NEAR(p.kl, epsilon, 1e-6 * epsilon) << epsilon;
    EXPECT_NEAR(p.policy.kl_to(old), epsilon, 1e-6 * epsilon);
    EXPECT_GT(p.lambda, 0.0);
    EXPECT_LT(p.lambda, 1.0);
    const Vec expected_mean = (1 - p.lambda) * old.mean() + p.lambda * estimate.mean();
    EXPECT_LT((p.policy.mean() - expected_mean).norm(), 1e-12);
  }
  // A larger bound allows a longer step.
  EXPECT_LT(project_onto_kl_bound(estimate, old, 0.5).lambda, project_onto_kl_bound(estimate, old, 2.0).lambda);
}

TEST(KlProjection, KeepsAnEstimateInsideTheBound) {
  const Gaussian old = wide_old_policy(4);
  const Gaussian near(old.mean() + Vec::Constant(4, 0.05), old.cov() * 0.95);
  const KlProjection p = project_onto_kl_bound(near, old, 1.0);
  EXPECT_EQ(p.lambda, 1.0);
  EXPECT_EQ(p.policy.mean(), near.mean());
  EXPECT_EQ(p.policy.cov(), near.cov());
  EXPECT_THROW(project_onto_kl_bound(near, old, 0.0), std::invalid_argument);
  EXPECT_THROW(project_onto_kl_bound(wide_old_policy(3), old, 1.0), std::invalid_argument);
}

TEST(ContractionBound, EvenContractionSpendsExactlyEpsilon) {
  for (int D : {1, 2, 30}) {
    for (double epsilon : {0.01, 1.0, 5.0}) {
      const double r = even_contraction_for_kl(epsilon, D);
      ASSERT_GT(r, 0.0);
      ASSERT_LT(r, 1.0);
      const Gaussian q(Vec::Zero(D), Mat::Identity(D, D));
      const Gaussian shrunk(Vec::Zero(D), Mat::Identity(D, D) * r);
      EXPECT_NEAR(shrunk.kl_to(q), epsilon, 1e-9 * (1 + epsilon)) << D << " " << epsilon;
    }
  }
}

TEST(ContractionBound, NoDirectionShrinksFasterThanTheEvenContraction) {
  const Gaussian old = wide_old_policy(30);
  Rng rng(5);
  const Gaussian estimate = rank_deficient_estimate(old, rng);
  const double epsilon = 1.0;
  const double r = even_contraction_for_kl(epsilon, 30);
  const KlProjection p = bound_contraction(estimate, old, epsilon);
  // Whitened by the old policy, every eigenvalue is at least r, and none the estimate had above r moved.
  const auto L = old.chol().triangularView<Eigen::Lower>();
  auto whitened_eigenvalues = [&](const Mat& cov) {
    const Mat half = L.solve(cov);
    return Vec(Eigen::SelfAdjointEigenSolver<Mat>(symmetrized(L.solve(half.transpose()))).eigenvalues());
  };
  const Vec a = whitened_eigenvalues(p.policy.cov());
  EXPECT_GE(a.minCoeff(), r * (1 - 1e-9));
  const Vec a_est = whitened_eigenvalues(estimate.cov());
  EXPECT_NEAR(a.maxCoeff(), a_est.maxCoeff(), 1e-9 * a_est.maxCoeff());
  EXPECT_GT(p.lambda, 0.5);  // 12 samples span at most 11 of 30 directions
  EXPECT_EQ(p.policy.mean(), estimate.mean());
  // Entropy falls by at most the even contraction's (D/2)|log r|.
  EXPECT_GE(p.policy.entropy(), old.entropy() + 15.0 * std::log(r) - 1e-9);
  EXPECT_LT(estimate.entropy(), old.entropy() + 15.0 * std::log(r));
}

TEST(WmlRegularization, RepsRealisesTheKlBoundInThirtyDimensions) {
  // REPS with 50 samples in 30-D: the plain estimate overshoots the bound many times over, the
  // projected one lands on it.
  const int D = 30;
  const Gaussian pi = wide_old_policy(D);
  Rng rng(11);
  const Mat theta = pi.sample(rng, 50);
  Vec R(50);
  for (int i = 0; i < 50; ++i) R[i] = -theta.row(i).squaredNorm();
  OutcomeSpace space;
  space.dim = 2;
  space.lo = Vec::Constant(2, -10);
  space.hi = Vec::Constant(2, 10);
  const Mat outcomes = theta.leftCols(2);
  UpdateSettings s;
  s.epsilon = 1.0;
  double kl_plain = 0, kl_projected = 0;
  for (const char* mode : {"none", "kl-projection"}) {
    s.wml_regularization = parse_wml_regularization(mode);
    RepsUpdate reps;
    Rng r2(1);
    UpdateInput in{pi, theta, R, outcomes, space, r2};
    UpdateReport report;
    const Gaussian next = reps.update(in, s, report);
    EXPECT_NEAR(report.kl, next.kl_to(pi), 1e-9 * (1 + report.kl));
    (std::string(mode) == "none" ? kl_plain : kl_projected) = report.kl;
    EXPECT_NEAR(report.wml_kl, kl_plain > 0 ? kl_plain : report.kl, 1e-9 * (1 + report.wml_kl));
  }
  EXPECT_GT(kl_plain, 5.0 * s.epsilon);
  EXPECT_NEAR(kl_projected, s.epsilon, 1e-6);
}

}  // namespace
}  // namespace es
