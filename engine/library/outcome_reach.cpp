#include "engine/library/outcome_reach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/error.hpp"

namespace es {
namespace {

double cross(const Vec& o, const Vec& a, const Vec& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Nearest point to p on the segment [a, b].
Vec nearest_on_segment(const Vec& p, const Vec& a, const Vec& b) {
  const Vec ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

}  // namespace

OutcomeReach::OutcomeReach(const Mat& outcomes) : dim_(static_cast<int>(outcomes.cols())) {
  if (outcomes.rows() == 0) throw InputError("the reach of an empty set of outcomes");
  if (dim_ != 1 && dim_ != 2) {
    throw InputError("a library's reach is computed for 1-D and 2-D outcomes (got " + std::to_string(dim_) + "-D)");
  }
  lo_ = outcomes.colwise().minCoeff().transpose();
  hi_ = outcomes.colwise().maxCoeff().transpose();
  if (dim_ == 1) {
    vertices_ = {lo_, hi_};
    if (lo_[0] == hi_[0]) vertices_.pop_back();
    return;
  }
  // Andrew's monotone chain.
  std::vector<Vec> p;
  p.reserve(static_cast<std::size_t>(outcomes.rows()));
  for (Eigen::Index i = 0; i < outcomes.rows(); ++i) p.push_back(outcomes.row(i).transpose());
  std::sort(p.begin(), p.end(),
            [](const Vec& a, const Vec& b) { return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]); });
  p.erase(std::unique(p.begin(), p.end(), [](const Vec& a, const Vec& b) { return a == b; }), p.end());
  if (p.size() < 3) {
    vertices_ = p;
    return;
  }
  std::vector<Vec> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  vertices_ = h;  // two vertices when all points are collinear
}

bool OutcomeReach::contains(const Vec& o, double tolerance) const {
  if (dim_ == 1) return o[0] >= lo_[0] - tolerance && o[0] <= hi_[0] + tolerance;
  if (vertices_.size() < 3) return (nearest(o) - o).norm() <= tolerance;
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const Vec& a = vertices_[i];
    const Vec& b = vertices_[(i + 1) % vertices_.size()];
    const double edge = (b - a).norm();
    if (cross(a, b, o) < -tolerance * edge) return false;
  }
  return true;
}

Vec OutcomeReach::nearest(const Vec& o) const {
  if (dim_ == 1) return Vec::Constant(1, std::clamp(o[0], lo_[0], hi_[0]));
  if (vertices_.size() == 1) return vertices_[0];
  if (vertices_.size() >= 3 && contains(o, 0.0)) return o;
  Vec best = vertices_[0];
  double best_d = std::numeric_limits<double>::infinity();
  const std::size_t edges = vertices_.size() == 2 ? 1 : vertices_.size();
  for (std::size_t i = 0; i < edges; ++i) {
    const Vec q = nearest_on_segment(o, vertices_[i], vertices_[(i + 1) % vertices_.size()]);
    const double d = (q - o).squaredNorm();
    if (d < best_d) best_d = d, best = q;
  }
  return best;
}

double OutcomeReach::area() const {
  if (dim_ == 1) return hi_[0] - lo_[0];
  if (vertices_.size() < 3) return 0.0;
  double a = 0;
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const Vec& p = vertices_[i];
    const Vec& q = vertices_[(i + 1) % vertices_.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

Vec OutcomeReach::sample(Rng& rng) const {
  if (dim_ == 1) return Vec::Constant(1, lo_[0] + rng.uniform() * (hi_[0] - lo_[0]));
  if (vertices_.size() < 3) {
    if (vertices_.size() == 1) return vertices_[0];
    return vertices_[0] + rng.uniform() * (vertices_[1] - vertices_[0]);
  }
  // The hull covers a good part of its box unless it is a thin sliver; cap the tries and fall
  // back to a point on the hull so that a sliver never loops for long.
  for (int tries = 0; tries < 100000; ++tries) {
    Vec p(2);
    p[0] = lo_[0] + rng.uniform() * (hi_[0] - lo_[0]);
    p[1] = lo_[1] + rng.uniform() * (hi_[1] - lo_[1]);
    if (contains(p, 0.0)) return p;
  }
  return nearest(0.5 * (lo_ + hi_));
}

}  // namespace es
