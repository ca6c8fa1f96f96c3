#pragma once
// Outcome features phi(o) of Sec. III: K radial basis functions centred on outcomes drawn at
// random from the current samples, phi_k(o) = exp(-|o - c_k|^2 / h_k), with the outlier-robust
// bandwidth h_k = (median_i |o_i - c_k|)^2.
#include "engine/core/rng.hpp"
#include "engine/core/types.hpp"

namespace es {

class RbfFeatures {
 public:
  RbfFeatures() = default;
  RbfFeatures(Mat centers, Vec bandwidths);

  // Draws min(K, N) distinct sample outcomes (rows of `outcomes`) as centres. A bandwidth of
  // zero (all outcomes equal) is replaced by `min_bandwidth`.
  static RbfFeatures choose(const Mat& outcomes, int K, Rng& rng, double min_bandwidth = 1e-18);

  int size() const { return static_cast<int>(centers_.rows()); }
  const Mat& centers() const { return centers_; }        // K x d
  const Vec& bandwidths() const { return bandwidths_; }  // K (h_k, squared length)
  // One row of features per row of `points` (N x d -> N x K).
  Mat evaluate(const Mat& points) const;

 private:
  Mat centers_;
  Vec bandwidths_;
};

}  // namespace es
