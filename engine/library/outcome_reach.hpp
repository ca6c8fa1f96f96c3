#pragma once
// The reach of a skill library: the convex hull of its skills' outcomes (an interval in 1-D, a
// polygon in 2-D). A target inside is one the library can be asked for directly; a target outside
// is answered with the nearest point of the hull, the nearest outcome the library's skills can be
// expected to reach by interpolation.
#include <vector>

#include "engine/core/rng.hpp"
#include "engine/core/types.hpp"

namespace es {

class OutcomeReach {
 public:
  // outcomes: N x d with d = 1 or 2 (InputError otherwise), N >= 1.
  explicit OutcomeReach(const Mat& outcomes);

  int dim() const { return dim_; }
  bool contains(const Vec& o, double tolerance = 1e-12) const;
  // The point of the hull nearest to o (o itself when inside).
  Vec nearest(const Vec& o) const;
  // A point drawn uniformly inside the hull (rejection from its bounding box; the hull's own
  // vertices for a hull without area).
  Vec sample(Rng& rng) const;
  double area() const;  // length in 1-D
  // Counter-clockwise hull vertices (2-D), or {min, max} (1-D); one vertex if all coincide.
  const std::vector<Vec>& vertices() const { return vertices_; }
  Vec lo() const { return lo_; }
  Vec hi() const { return hi_; }

 private:
  int dim_ = 2;
  std::vector<Vec> vertices_;
  Vec lo_, hi_;
};

}  // namespace es
