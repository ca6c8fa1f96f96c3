#include "engine/policy/gaussian.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "engine/policy/weighted_ml.hpp"

namespace es {
namespace {

TEST(Gaussian, EntropyAndKlMatchClosedForms) {
  Mat cov(2, 2);
  cov << 2.0, 0.3, 0.3, 0.5;
  const Gaussian p(Vec::Zero(2), cov);
  const double expected = 0.5 * std::log(std::pow(2 * std::numbers::pi * std::numbers::e, 2) * cov.determinant());
  EXPECT_NEAR(p.entropy(), expected, 1e-12);
  // KL between 1-D Gaussians: log(s2/s1) + (s1^2 + (m1-m2)^2) / (2 s2^2) - 1/2.
  const Gaussian a(Vec::Constant(1, 1.0), Mat::Constant(1, 1, 0.25));
  const Gaussian b(Vec::Constant(1, -0.5), Mat::Constant(1, 1, 4.0));
  EXPECT_NEAR(a.kl_to(b), std::log(2.0 / 0.5) + (0.25 + 2.25) / 8.0 - 0.5, 1e-12);
  EXPECT_NEAR(a.kl_to(a), 0.0, 1e-14);
}

TEST(Gaussian, SeededSamplingIsReproducibleAndHasTheRightMoments) {
  Mat cov(2, 2);
  cov << 1.0, 0.8, 0.8, 1.0;
  const Gaussian g(Vec::Constant(2, 3.0), cov);
  Rng r1(42), r2(42);
  const Mat a = g.sample(r1, 20000), b = g.sample(r2, 20000);
  EXPECT_EQ(a, b);
  const Eigen::RowVector2d m = a.colwise().mean();
  EXPECT_NEAR(m[0], 3.0, 0.03);
  const Mat c = (a.rowwise() - m).transpose() * (a.rowwise() - m) / 20000.0;
  EXPECT_NEAR(c(0, 1), 0.8, 0.03);
}

TEST(Gaussian, RejectsCovariancesThatAreNotPositiveDefinite) {
  Mat bad(2, 2);
  bad << 1.0, 2.0, 2.0, 1.0;
  EXPECT_THROW(Gaussian(Vec::Zero(2), bad), std::invalid_argument);
  auto repaired = Gaussian::make_repaired(Vec::Zero(2), bad);
  ASSERT_TRUE(repaired.has_value());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat>(repaired->cov()).eigenvalues().minCoeff(), 0.0);
  Mat nan = Mat::Identity(2, 2);
  nan(0, 0) = std::nan("");
  EXPECT_FALSE(Gaussian::make_repaired(Vec::Zero(2), nan).has_value());
}

TEST(Gaussian, FromCholeskyKeepsAFactorItsCovarianceCannotGiveBack) {
  // L = [[1, 0], [1, 1e-30]]: cov = [[1, 1], [1, 1 + 1e-60]] rounds to a singular matrix, which
  // the covariance constructor rejects; the factor still holds the 1e-30 direction.
  Mat L(2, 2);
  L << 1.0, 0.0, 1.0, 1e-30;
  const Gaussian g = Gaussian::from_cholesky(Vec::Zero(2), L);
  EXPECT_EQ(g.chol(), L);
  EXPECT_THROW(Gaussian(Vec::Zero(2), g.cov()), std::invalid_argument);
  EXPECT_NEAR(g.log_det_cov(), 2.0 * std::log(1e-30), 1e-12);
  EXPECT_NEAR(g.entropy(), std::log(2 * std::numbers::pi * std::numbers::e) + std::log(1e-30), 1e-12);
  EXPECT_NEAR(g.kl_to(g), 0.0, 1e-12);
  Mat upper = L;
  upper(0, 1) = 0.1;
  EXPECT_THROW(Gaussian::from_cholesky(Vec::Zero(2), upper), std::invalid_argument);
  Mat negative = L;
  negative(1, 1) = -1e-30;
  EXPECT_THROW(Gaussian::from_cholesky(Vec::Zero(2), negative), std::invalid_argument);
  Mat nan = L;
  nan(1, 0) = std::nan("");
  EXPECT_THROW(Gaussian::from_cholesky(Vec::Zero(2), nan), std::invalid_argument);
  EXPECT_THROW(Gaussian::from_cholesky(Vec::Zero(3), L), std::invalid_argument);
}

TEST(WeightedMl, MatchesAHandWorkedExample) {
  // theta = {0, 1, 3} with weights {1, 1, 2}:
  //   mu = (0 + 1 + 6) / 4 = 1.75
  //   sum w (theta - mu)^2 = 3.0625 + 0.5625 + 2 * 1.5625 = 6.75
  //   Z = (4^2 - (1 + 1 + 4)) / 4 = 2.5  ->  Sigma = 2.7
  Mat theta(3, 1);
  theta << 0, 1, 3;
  Vec w(3);
  w << 1, 1, 2;
  auto r = weighted_ml(theta, w);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->policy.mean()[0], 1.75, 1e-14);
  EXPECT_NEAR(r->policy.cov()(0, 0), 2.7, 1e-14);
  EXPECT_NEAR(r->effective_sample_size, 16.0 / 6.0, 1e-14);
  // Equal weights give the unbiased sample covariance.
  auto u = weighted_ml(theta, Vec::Ones(3));
  EXPECT_NEAR(u->policy.cov()(0, 0),
              ((0 - 4.0 / 3) * (0 - 4.0 / 3) + (1 - 4.0 / 3) * (1 - 4.0 / 3) + (3 - 4.0 / 3) * (3 - 4.0 / 3)) / 2,
              1e-12);
}

TEST(WeightedMl, RejectsDegenerateWeightsAndRepairsRankDeficiency) {
  Mat theta = Mat::Random(5, 3);
  Vec one_hot = Vec::Zero(5);
  one_hot[2] = 1;
  EXPECT_FALSE(weighted_ml(theta, one_hot).has_value());
  Vec negative = Vec::Ones(5);
  negative[0] = -1;
  EXPECT_FALSE(weighted_ml(theta, negative).has_value());
  // Two samples in 3-D: rank 1, must come back positive definite.
  Vec two = Vec::Zero(5);
  two[0] = two[1] = 1;
  auto r = weighted_ml(theta, two);
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(r->repaired);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat>(r->policy.cov()).eigenvalues().minCoeff(), 0.0);
}

}  // namespace
}  // namespace es
