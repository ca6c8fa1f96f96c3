#pragma once
// Per-iteration diagnostics of the samples an iteration drew.
#include "engine/core/types.hpp"

namespace es {

// Entropy of a Gaussian fitted to the outcomes (N x d), 0.5 log det(2 pi e Sigma_ML). This is
// the estimator whose magnitudes match the paper's tables.
double outcome_entropy_gaussian(const Mat& outcomes);
// Kozachenko-Leonenko k-nearest-neighbour estimate:
//   H = psi(N) - psi(k) + log V_d + d/N sum_i log r_i,   r_i = distance to the k-th neighbour.
double outcome_entropy_knn(const Mat& outcomes, int k = 3);
// Plug-in entropy of the class frequencies of a finite outcome space (column 0 = class index).
double outcome_entropy_discrete(const Mat& outcomes, int classes);
// Area of the convex hull of 2-D points (Andrew's monotone chain); for 1-D outcomes the length
// of their range.
double outcome_area(const Mat& outcomes);

}  // namespace es
