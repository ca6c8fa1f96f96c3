#pragma once
// Frame times of a window run: median and 95th percentile, for the benchmark.
#include <string>
#include <vector>

namespace es::studio {

class FrameStats {
 public:
  void add(double ms) { ms_.push_back(ms); }
  int count() const { return static_cast<int>(ms_.size()); }
  double percentile(double p) const;  // nearest rank, p in [0, 100]; 0 if empty
  // "frames 600  median 7.91 ms  p95 12.40 ms  max 20.1 ms"
  std::string report() const;

 private:
  std::vector<double> ms_;
};

}  // namespace es::studio
