#include "engine/learning/metric_history.hpp"

#include <gtest/gtest.h>

namespace es {
namespace {

IterationMetrics entry(int i) {
  IterationMetrics m;
  m.iteration = i;
  m.reward_mean = -0.5 * i;
  return m;
}

// Across chunk boundaries, a copy is a value: what the original appends afterwards (into its
// partial chunk or into a new full one) never shows in the copy, and both read back in order.
TEST(MetricHistory, CopiesAreValuesAcrossChunks) {
  MetricHistory h;
  EXPECT_TRUE(h.empty());
  const int n = 3 * static_cast<int>(MetricHistory::kChunk) + 17;
  for (int i = 0; i < n; ++i) h.push_back(entry(i));
  const MetricHistory copy = h;
  for (int i = n; i < n + static_cast<int>(MetricHistory::kChunk); ++i) h.push_back(entry(i));
  ASSERT_EQ(copy.size(), static_cast<std::size_t>(n));
  ASSERT_EQ(h.size(), static_cast<std::size_t>(n) + MetricHistory::kChunk);
  int expected = 0;
  for (const IterationMetrics& m : copy) {
    EXPECT_EQ(m.iteration, expected);
    EXPECT_EQ(m.reward_mean, -0.5 * expected);
    ++expected;
  }
  EXPECT_EQ(expected, n);
  EXPECT_EQ(copy.back().iteration, n - 1);
  EXPECT_EQ(h.back().iteration, n + static_cast<int>(MetricHistory::kChunk) - 1);
  for (std::size_t i = 0; i < h.size(); ++i) ASSERT_EQ(h[i].iteration, static_cast<int>(i));

  const std::vector<IterationMetrics> v = copy.to_vector();
  ASSERT_EQ(v.size(), copy.size());
  EXPECT_EQ(v[MetricHistory::kChunk].iteration, static_cast<int>(MetricHistory::kChunk));
  const MetricHistory rebuilt(v);
  ASSERT_EQ(rebuilt.size(), copy.size());
  EXPECT_EQ(rebuilt.back().iteration, n - 1);

  h.clear();
  EXPECT_TRUE(h.empty());
  EXPECT_EQ(copy.size(), static_cast<std::size_t>(n));
}

}  // namespace
}  // namespace es
