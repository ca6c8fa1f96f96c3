#include "engine/metrics/metrics.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "engine/core/rng.hpp"
#include "engine/policy/gaussian.hpp"

namespace es {
namespace {

TEST(Metrics, EntropyEstimatorsRecoverAGaussiansEntropy) {
  Mat cov(2, 2);
  cov << 0.04, 0.01, 0.01, 0.09;
  const Gaussian g(Vec::Zero(2), cov);
  Rng rng(8);
  const Mat x = g.sample(rng, 4000);
  EXPECT_NEAR(outcome_entropy_gaussian(x), g.entropy(), 0.05);
  EXPECT_NEAR(outcome_entropy_knn(x, 3), g.entropy(), 0.1);
  // 1-D: 0.5 log(2 pi e s^2).
  const Gaussian h(Vec::Zero(1), Mat::Constant(1, 1, 2.0));
  const Mat y = h.sample(rng, 4000);
  EXPECT_NEAR(outcome_entropy_knn(y, 3), h.entropy(), 0.1);
}

TEST(Metrics, DiscreteEntropyAndHullArea) {
  Mat classes(4, 1);
  classes << 0, 1, 2, 3;
  EXPECT_NEAR(outcome_entropy_discrete(classes, 5), std::log(4.0), 1e-12);
  Mat square(5, 2);
  square << 0, 0, 2, 0, 2, 2, 0, 2, 1, 1;  // interior point does not count
  EXPECT_NEAR(outcome_area(square), 4.0, 1e-12);
  Mat line(3, 2);
  line << 0, 0, 1, 1, 2, 2;
  EXPECT_NEAR(outcome_area(line), 0.0, 1e-12);
}

}  // namespace
}  // namespace es
