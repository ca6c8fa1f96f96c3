#pragma once
// Weighted maximum likelihood estimate of the new Gaussian policy (Sec. II-E).
#include <optional>

#include "engine/policy/gaussian.hpp"

namespace es {

struct WeightedMlResult {
  Gaussian policy;
  double effective_sample_size = 0;  // (sum w)^2 / sum w^2
  bool repaired = false;             // covariance needed its eigenvalues lifted
};

// mu_pi = sum w_i theta_i / sum w_i,
// Sigma_pi = sum w_i (theta_i - mu_pi)(theta_i - mu_pi)^T / Z,  Z = ((sum w)^2 - sum w^2) / sum w.
// theta is N x D (one sample per row); w are non-negative, not necessarily normalised.
// Returns nullopt when the weights are degenerate (a single sample carries all the mass, so
// Z = 0) or the estimate cannot be made positive definite.
std::optional<WeightedMlResult> weighted_ml(const Mat& theta, const Vec& w);

double effective_sample_size(const Vec& w);

}  // namespace es
