// Seeded regression values: one short run per task and algorithm at the task's defaults (beta,
// epsilon, outcome space), with its numbers after the last iteration as recorded from this code
// (commit "Seeded regression values ..."). They change only when the numbers a user sees change:
// a change that moves them must say why in its commit and re-record them here
// (ES_PRINT_REGRESSION=1 prints the new ones). The tolerance (1e-7 relative) absorbs the
// compiler's rounding differences between the Release and sanitizer builds, nothing else.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "engine/learning/experiment.hpp"

namespace es {
namespace {

struct Recorded {
  const char* task;
  const char* algorithm;
  double policy_entropy, outcome_entropy, reward_mean, kl;
};

// 3 iterations x 12 samples x 1 trial, seed 11, one thread.
constexpr Recorded kRecorded[] = {
    {"reacher", "reps", -117.46265125779226, -1.5968278015682609, -58604.318620466838, 52.031096781463589},
    {"reacher", "empowered", -114.26403426719199, -0.1879142815379824, -32947.891586392398, 35.931145682405798},
    {"reacher", "more", 109.41427327284947, -0.35705420578146718, -204109.34134813931, 0.49999999999889155},
    {"table-tennis", "reps", -122.75262580767374, -1.9753064171106614, 5.4383575632480907, 23.364348082602135},
    {"table-tennis", "empowered", -123.08211467906101, -1.9416064117199268, 6.4338834977080426, 21.545948679104555},
    {"table-tennis", "more", -36.632666502357267, -1.5616990180201888, 5.8111191126496449, 0.30000000000011795},
    {"puck", "reps", -27.970780020927176, 0.66627773277207414, -575.40863251958888, 25.025018118814799},
    {"puck", "empowered", -41.529892539618274, 1.0870060351123276, -580.4997460317478, 15.606791039645898},
    {"puck", "more", 65.892465797357715, 1.2150350562633843, -914.85893701562964, 0.49999999999910472},
};

bool close(double recorded, double got) {
  return std::abs(got - recorded) <= 1e-7 * std::max(1.0, std::abs(recorded));
}

TEST(SeededRegression, ShortRunsPerTaskAndAlgorithmKeepTheirNumbers) {
  const bool print = std::getenv("ES_PRINT_REGRESSION") != nullptr;
  for (const Recorded& r : kRecorded) {
    ExperimentConfig c = ExperimentConfig::for_task(r.task);
    c.algorithm = r.algorithm;
    c.iterations = 3;
    c.samples = 12;
    c.trials = 1;
    c.threads = 1;
    c.seed = 11;
    const ExperimentResult result = run_experiment(c, {});
    const IterationMetrics& m = result.trials.at(0).curve.back();
    if (print) {
      std::printf("    {\"%s\", \"%s\", %.17g, %.17g, %.17g, %.17g},\n", r.task, r.algorithm, m.policy_entropy,
                  m.outcome_entropy, m.reward_mean, m.kl);
      continue;
    }
    const std::string what = std::string(r.task) + " " + r.algorithm;
    EXPECT_PRED2(close, r.policy_entropy, m.policy_entropy) << what << ": policy entropy";
    EXPECT_PRED2(close, r.outcome_entropy, m.outcome_entropy) << what << ": outcome entropy";
    EXPECT_PRED2(close, r.reward_mean, m.reward_mean) << what << ": mean reward";
    EXPECT_PRED2(close, r.kl, m.kl) << what << ": realised KL";
  }
}

}  // namespace
}  // namespace es
