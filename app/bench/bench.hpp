#pragma once
// `empowered bench`: timings of the hot paths, each reported beside a baseline measured in the
// same run (a ratio), never asserted in a unit test. Each subsystem adds one section.
#include <functional>
#include <ostream>
#include <string>

namespace es::app::bench {

// Median wall time of one call of f over repeats lasting at least min_seconds in all.
double seconds_per_call(const std::function<void()>& f, double min_seconds = 0.5, int min_repeats = 5);

struct BenchOptions {
  int threads = 2;
  double min_seconds = 0.5;  // per measurement
};

void reacher_section(std::ostream& out, const BenchOptions& o);       // app/bench/reacher_bench.cpp
void table_tennis_section(std::ostream& out, const BenchOptions& o);  // app/bench/table_tennis_bench.cpp
void render_section(std::ostream& out, const BenchOptions& o);        // app/bench/render_bench.cpp

}  // namespace es::app::bench
