#include "engine/learning/metric_history.hpp"

namespace es {

MetricHistory::MetricHistory(const std::vector<IterationMetrics>& entries) {
  for (const IterationMetrics& m : entries) push_back(m);
}

void MetricHistory::push_back(const IterationMetrics& m) {
  tail_.push_back(m);
  if (tail_.size() < kChunk) return;
  full_.push_back(std::make_shared<const std::vector<IterationMetrics>>(std::move(tail_)));
  tail_ = {};
  tail_.reserve(kChunk);
}

void MetricHistory::clear() {
  full_.clear();
  tail_.clear();
}

std::vector<IterationMetrics> MetricHistory::to_vector() const {
  std::vector<IterationMetrics> out;
  out.reserve(size());
  for (const auto& chunk : full_) out.insert(out.end(), chunk->begin(), chunk->end());
  out.insert(out.end(), tail_.begin(), tail_.end());
  return out;
}

}  // namespace es
