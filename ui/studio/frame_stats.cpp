#include "ui/studio/frame_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace es::studio {

double FrameStats::percentile(double p) const {
  if (ms_.empty()) return 0.0;
  std::vector<double> v = ms_;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(v.size())));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

std::string FrameStats::report() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "frames %d  median %.2f ms  p95 %.2f ms  max %.2f ms", count(), percentile(50),
                percentile(95), percentile(100));
  return buf;
}

}  // namespace es::studio
