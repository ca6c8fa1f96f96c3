#pragma once
// Keeps a weighted-ML estimate inside the KL bound it was derived under.
//
// The dual of eq. 7 bounds KL(p || q) between the sample weights and the old policy, but the
// Gaussian fitted to those weights (Sec. II-E) can be much farther from q: with 50 samples in 30
// dimensions and an effective sample size near N/e, the weighted covariance is rank deficient and
// the realised KL(pi_new || q) was measured at many times epsilon on the reacher. The estimate is
// therefore moved back along the straight line between the old and the fitted Gaussian,
//   mean(lambda) = (1 - lambda) mu_q + lambda mu_wml,
//   cov(lambda)  = (1 - lambda) Sigma_q + lambda Sigma_wml,
// with the largest lambda in [0, 1] for which KL(pi(lambda) || q) <= epsilon. KL(. || q) is convex
// along that line and zero at lambda = 0, hence non-decreasing, and bisection finds lambda.
#include "engine/policy/gaussian.hpp"

namespace es {

struct KlProjection {
  Gaussian policy;
  double lambda = 1.0;  // 1: the estimate already satisfied the bound
  double kl = 0.0;      // KL(policy || old)
};

// Throws std::invalid_argument if epsilon is not positive or the dimensions differ.
KlProjection project_onto_kl_bound(const Gaussian& estimate, const Gaussian& old, double epsilon);

// The contraction a KL of epsilon allows when spread evenly over all D directions: the r < 1
// with (D/2)(r - 1 - log r) = epsilon, i.e. KL(N(0, r I) || N(0, I)) = epsilon.
double even_contraction_for_kl(double epsilon, Eigen::Index D);

// Bounds only the contraction: in the old policy's whitened frame the estimate's covariance
// eigenvalues are lifted to at least r = even_contraction_for_kl(epsilon, D); the mean and any
// expansion are kept. Entropy can then drop by at most (D/2)|log r| per update, the drop of a
// KL-epsilon update that shrinks every direction alike, however few effective samples span
// the estimate. `lambda` reports the fraction of directions that were lifted.
KlProjection bound_contraction(const Gaussian& estimate, const Gaussian& old, double epsilon);

}  // namespace es
