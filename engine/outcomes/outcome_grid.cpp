#include "engine/outcomes/outcome_grid.hpp"

#include <cmath>
#include <stdexcept>

namespace es {

OutcomeGrid OutcomeGrid::make(const Vec& lo, const Vec& hi, int cells_per_axis) {
  if (lo.size() != hi.size() || lo.size() < 1 || cells_per_axis < 1 || !(hi.array() > lo.array()).all()) {
    throw std::invalid_argument("OutcomeGrid: invalid domain");
  }
  OutcomeGrid g;
  g.lo = lo;
  g.hi = hi;
  g.cells_per_axis = cells_per_axis;
  const auto d = lo.size();
  Eigen::Index C = 1;
  for (Eigen::Index a = 0; a < d; ++a) C *= cells_per_axis;
  const Vec step = (hi - lo) / cells_per_axis;
  g.points.resize(C, d);
  for (Eigen::Index c = 0; c < C; ++c) {
    Eigen::Index rest = c;
    for (Eigen::Index a = 0; a < d; ++a) {
      g.points(c, a) = lo[a] + (static_cast<double>(rest % cells_per_axis) + 0.5) * step[a];
      rest /= cells_per_axis;
    }
  }
  g.log_cell_volume = step.array().log().sum();
  return g;
}

}  // namespace es
