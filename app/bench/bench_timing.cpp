#include <algorithm>
#include <chrono>
#include <vector>

#include "app/bench/bench.hpp"

namespace es::app::bench {

double seconds_per_call(const std::function<void()>& f, double min_seconds, int min_repeats) {
  using clock = std::chrono::steady_clock;
  f();  // warm-up: caches, allocator, lazy statics
  std::vector<double> times;
  const auto start = clock::now();
  while (static_cast<int>(times.size()) < min_repeats ||
         std::chrono::duration<double>(clock::now() - start).count() < min_seconds) {
    const auto t0 = clock::now();
    f();
    times.push_back(std::chrono::duration<double>(clock::now() - t0).count());
  }
  std::nth_element(times.begin(), times.begin() + static_cast<long>(times.size() / 2), times.end());
  return times[times.size() / 2];
}

}  // namespace es::app::bench
