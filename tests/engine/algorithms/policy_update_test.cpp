// The policy updates on problems whose answer is known.
#include <gtest/gtest.h>

#include "engine/algorithms/algorithm_registry.hpp"
#include "engine/algorithms/empowered_update.hpp"
#include "engine/algorithms/more_update.hpp"
#include "engine/algorithms/reps_update.hpp"
#include "engine/core/error.hpp"
#include "tests/engine/box_space.hpp"

namespace es {
namespace {

using testing::box_space;

// Runs `iterations` updates on R(theta) = -|theta - optimum|^2 with theta as its own outcome.
Gaussian optimise(PolicyUpdate& update, const UpdateSettings& s, int iterations, std::vector<double>* kls = nullptr) {
  const Vec optimum = (Vec(2) << 2.0, -1.0).finished();
  Gaussian pi(Vec::Zero(2), Mat::Identity(2, 2) * 4.0);
  Rng rng(17);
  const OutcomeSpace space = box_space();
  for (int it = 0; it < iterations; ++it) {
    const Mat theta = pi.sample(rng, 200);
    Vec R(theta.rows());
    for (Eigen::Index i = 0; i < theta.rows(); ++i) R[i] = -(theta.row(i).transpose() - optimum).squaredNorm();
    UpdateInput in{pi, theta, R, theta, space, rng};
    UpdateReport report;
    pi = update.update(in, s, report);
    if (kls) kls->push_back(report.kl);
  }
  return pi;
}

TEST(Reps, ReachesTheOptimumOfAQuadraticReward) {
  RepsUpdate reps;
  UpdateSettings s;
  s.epsilon = 0.5;
  std::vector<double> kls;
  const Gaussian pi = optimise(reps, s, 40, &kls);
  EXPECT_NEAR(pi.mean()[0], 2.0, 0.05);
  EXPECT_NEAR(pi.mean()[1], -1.0, 0.05);
  EXPECT_LT(pi.cov().trace(), 0.05);
  // The realised KL of the fitted Gaussian stays close to the bound (200 samples in 2-D).
  for (double kl : kls) {
    EXPECT_LT(kl, 2.0 * s.epsilon);
    EXPECT_GT(kl, 0.25 * s.epsilon);
  }
}

TEST(Empowered, BetaZeroIsExactlyReps) {
  RepsUpdate reps;
  EmpoweredUpdate emp;
  UpdateSettings s;
  s.beta = 0.0;
  const Gaussian a = optimise(reps, s, 5), b = optimise(emp, s, 5);
  EXPECT_LT((a.mean() - b.mean()).norm(), 1e-12);
  EXPECT_LT((a.cov() - b.cov()).norm(), 1e-12);
}

TEST(Empowered, SmallBetaApproachesRepsAndLargeBetaKeepsMoreOutcomeEntropy) {
  RepsUpdate reps;
  EmpoweredUpdate small, large;
  UpdateSettings s;
  s.epsilon = 0.5;
  const Gaussian r = optimise(reps, s, 10);
  s.beta = 1e-4;
  const Gaussian a = optimise(small, s, 10);
  s.beta = 3.0;
  const Gaussian b = optimise(large, s, 10);
  EXPECT_LT((a.mean() - r.mean()).norm(), 0.05);
  EXPECT_NEAR(a.entropy(), r.entropy(), 0.1);
  // Here outcome = theta, so keeping outcome entropy means keeping policy entropy.
  EXPECT_GT(b.entropy(), r.entropy() + 0.5);
}

TEST(Empowered, FiniteOutcomeSpaceFavoursRareClasses) {
  // Two classes, one rare; equal rewards. The entropy bonus must move weight to the rare one.
  OutcomeSpace s2;
  s2.name = "zones";
  s2.finite = true;
  s2.dim = 1;
  s2.labels = {"a", "b"};
  Gaussian pi(Vec::Zero(1), Mat::Identity(1, 1));
  Rng rng(1);
  Mat theta = pi.sample(rng, 40);
  Mat outcome(40, 1);
  Vec R(40);
  for (int i = 0; i < 40; ++i) {
    outcome(i, 0) = i < 8 ? 1 : 0;
    R[i] = 0.01 * theta(i, 0);
  }
  EmpoweredUpdate emp;
  UpdateSettings s;
  s.beta = 1.0;
  UpdateInput in{pi, theta, R, outcome, s2, rng};
  UpdateReport report;
  emp.update(in, s, report);
  EXPECT_TRUE(report.converged);
  EXPECT_GT(report.weights.head(8).sum(), 8.0 / 40.0 + 0.05);
}

TEST(More, QuadraticFitRecoversAKnownModelWithHalvedCrossTerms) {
  Rng rng(3);
  Mat A(3, 3);
  A << -2.0, 0.4, 0.1, 0.4, -1.0, -0.3, 0.1, -0.3, -0.5;
  const Vec r = (Vec(3) << 0.5, -1.0, 0.2).finished();
  Mat z(200, 3);
  Vec y(200);
  for (int i = 0; i < 200; ++i) {
    z.row(i) = rng.normal_vector(3).transpose();
    // Written as sums: GCC 12 flags Eigen's vectorised dot of 3-vectors (-Warray-bounds, a false positive).
    double quad = 0, lin = 0;
    for (int a = 0; a < 3; ++a) {
      lin += r[a] * z(i, a);
      for (int b = 0; b < 3; ++b) quad += z(i, a) * A(a, b) * z(i, b);
    }
    y[i] = quad + lin + 7.0;
  }
  const QuadraticModel m = fit_quadratic(z, y, 1e-10);
  ASSERT_TRUE(m.ok);
  EXPECT_LT((m.A - A).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((m.r - r).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(m.c, 7.0, 1e-6);
}

TEST(More, KeepsTheKlBoundAndTheEntropySchedule) {
  MoreUpdate more;
  UpdateSettings s;
  s.epsilon = 0.3;
  s.more_gamma = 0.9;
  s.more_h0 = -3.0;
  s.more_pool = 400;
  const Vec optimum = (Vec(2) << 2.0, -1.0).finished();
  Gaussian pi(Vec::Zero(2), Mat::Identity(2, 2) * 4.0);
  Rng rng(5);
  const OutcomeSpace space = box_space();
  for (int it = 0; it < 15; ++it) {
    const Mat theta = pi.sample(rng, 60);
    Vec R(theta.rows());
    for (Eigen::Index i = 0; i < theta.rows(); ++i) R[i] = -(theta.row(i).transpose() - optimum).squaredNorm();
    UpdateInput in{pi, theta, R, theta, space, rng};
    UpdateReport report;
    const double H_old = pi.entropy();
    const Gaussian next = more.update(in, s, report);
    ASSERT_FALSE(report.fallback) << report.warnings.front();
    EXPECT_LE(next.kl_to(pi), s.epsilon * (1 + 1e-6));
    EXPECT_GE(next.entropy(), s.more_gamma * (H_old - s.more_h0) + s.more_h0 - 1e-6);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat>(next.cov()).eigenvalues().minCoeff(), 0.0);
    pi = next;
  }
  EXPECT_LT((pi.mean() - optimum).norm(), 0.2);
}

}  // namespace
}  // namespace es

namespace es {
namespace {

// The algorithm registry: every entry builds the update it names, and what the UI and the checks
// ask of an algorithm is stated by it, not derived from its name elsewhere.
TEST(AlgorithmRegistry, EveryEntryBuildsItsUpdateAndDescribesItself) {
  ASSERT_EQ(algorithm_registry().size(), policy_update_names().size());
  for (const AlgorithmEntry& e : algorithm_registry()) {
    EXPECT_EQ(e.make()->name(), e.name);
    EXPECT_FALSE(e.label.empty());
    EXPECT_GT(e.max_parameter_dim, 0);
    EXPECT_EQ(&find_algorithm(e.name), &e);
  }
  EXPECT_TRUE(find_algorithm("empowered").uses_beta);
  EXPECT_FALSE(find_algorithm("reps").uses_beta);
  EXPECT_TRUE(find_algorithm("more").keeps_pool);
  EXPECT_FALSE(find_algorithm("more").kl_bounded_weights);
  EXPECT_LT(find_algorithm("more").max_parameter_dim, find_algorithm("reps").max_parameter_dim);
  EXPECT_EQ(algorithm_or_null("cma-es"), nullptr);
  try {
    find_algorithm("cma-es");
    ADD_FAILURE() << "an unknown algorithm was found";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("reps, empowered, more"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace es
