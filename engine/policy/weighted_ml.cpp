#include "engine/policy/weighted_ml.hpp"

namespace es {

double effective_sample_size(const Vec& w) {
  const double s = w.sum();
  const double s2 = w.squaredNorm();
  return s2 > 0 ? s * s / s2 : 0.0;
}

std::optional<WeightedMlResult> weighted_ml(const Mat& theta, const Vec& w) {
  const double sum_w = w.sum();
  if (!(sum_w > 0) || !w.allFinite() || (w.array() < 0).any()) return std::nullopt;
  const double Z = (sum_w * sum_w - w.squaredNorm()) / sum_w;
  if (!(Z > 1e-12 * sum_w)) return std::nullopt;
  const Vec mu = theta.transpose() * w / sum_w;
  const Mat centred = theta.rowwise() - mu.transpose();
  Mat sigma = centred.transpose() * w.asDiagonal() * centred / Z;
  sigma = symmetrized(sigma);

  WeightedMlResult result;
  result.effective_sample_size = effective_sample_size(w);
  Eigen::LLT<Mat> llt(sigma);
  bool ok = llt.info() == Eigen::Success && (Mat(llt.matrixL()).diagonal().array() > 0).all();
  if (ok) {
    result.policy = Gaussian(mu, sigma);
    return result;
  }
  // With fewer effective samples than dimensions the estimate is rank deficient; lift the
  // missing directions to a tiny fraction of the largest variance rather than fail.
  auto repaired = Gaussian::make_repaired(mu, sigma, 1e-10);
  if (!repaired) return std::nullopt;
  result.policy = *repaired;
  result.repaired = true;
  return result;
}

}  // namespace es
