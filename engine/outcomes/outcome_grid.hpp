#pragma once
// Midpoint-rule quadrature over a box, for the integral over the outcome domain in eq. 7:
//   integral f(o) do  ~=  sum_c f(o_c) * cell_volume.
#include "engine/core/types.hpp"

namespace es {

struct OutcomeGrid {
  Vec lo, hi;
  int cells_per_axis = 0;
  Mat points;  // C x d cell centres, x fastest
  double log_cell_volume = 0.0;

  static OutcomeGrid make(const Vec& lo, const Vec& hi, int cells_per_axis);
};

}  // namespace es
