#pragma once
// `empowered bench`: timings of the hot paths, each reported beside a baseline measured in the
// same run (a ratio), never asserted in a unit test. Each subsystem adds one section; every
// printed figure is also recorded under a stable name for `--json FILE`.
#include <functional>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "engine/learning/learner.hpp"

namespace es::app::bench {

// Median time of one call of f over repeats lasting at least min_seconds in all. Wall-clock
// time: for measurements on several threads.
double seconds_per_call(const std::function<void()>& f, double min_seconds = 0.5, int min_repeats = 5);
// The same in CPU time of the process: for one-thread measurements, which then do not count
// the time other processes take on a shared machine (the ratios stay those of an idle one).
double cpu_seconds_per_call(const std::function<void()>& f, double min_seconds = 0.5, int min_repeats = 5);

// One printed figure: "  what ......  12.345 ms extra".
void line(std::ostream& out, const std::string& what, double seconds, const std::string& extra = "");
// "what 1.234" (a ratio beside a figure).
std::string ratio_text(const char* what, double r);
// "1thread", "2threads": the suffix of figure names.
std::string threads_name(int n);
// The vector instructions this binary was compiled for (CMakeLists.txt, ES_SIMD): "baseline" or
// "x86-64-v3". Figures of the two builds differ (README, "Performance"), so bench names it.
constexpr const char* vector_instructions() {
#if defined(__AVX2__) && defined(__FMA__)
  return "x86-64-v3";
#else
  return "baseline";
#endif
}

// CPU seconds of one `algo` update on the samples of `it` (an iteration of `learner`), the update
// object kept from call to call as a run keeps it.
double update_seconds(const std::string& algo, const Learner& learner, const IterationResult& it,
                      const UpdateSettings& s, double min_seconds);

struct BenchOptions {
  int threads = 2;
  double min_seconds = 0.5;  // per measurement
};

// Figures by name ("reacher.update_ms.empowered"), in the order they were added.
class BenchFigures {
 public:
  void add(const std::string& name, double value);
  double at(const std::string& name) const;
  nlohmann::ordered_json to_json() const;  // {"name": value, ...}
 private:
  std::vector<std::pair<std::string, double>> figures_;
};

void reacher_section(std::ostream& out, const BenchOptions& o, BenchFigures& f);       // reacher_bench.cpp
void table_tennis_section(std::ostream& out, const BenchOptions& o, BenchFigures& f);  // table_tennis_bench.cpp
void render_section(std::ostream& out, const BenchOptions& o, BenchFigures& f);        // render_bench.cpp

}  // namespace es::app::bench
