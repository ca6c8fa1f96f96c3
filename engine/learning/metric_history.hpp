#pragma once
// A session's metric history as its snapshots carry it: one IterationMetrics per completed
// iteration, appended by the learner thread and copied into every snapshot it publishes. A plain
// vector made each publish copy the whole history, so a live session slowed down the longer it
// ran (at 400 iterations a second, a 10-minute session's history is 23 MB). Full chunks are
// immutable and shared between copies; a copy costs a pointer per chunk and the entries of the
// last, partial one.
#include <cstddef>
#include <iterator>
#include <memory>
#include <vector>

#include "engine/learning/learner.hpp"

namespace es {

class MetricHistory {
 public:
  static constexpr std::size_t kChunk = 256;

  MetricHistory() = default;
  explicit MetricHistory(const std::vector<IterationMetrics>& entries);

  void push_back(const IterationMetrics& m);
  void clear();

  std::size_t size() const { return full_.size() * kChunk + tail_.size(); }
  bool empty() const { return size() == 0; }
  const IterationMetrics& operator[](std::size_t i) const {
    return i < full_.size() * kChunk ? (*full_[i / kChunk])[i % kChunk] : tail_[i - full_.size() * kChunk];
  }
  const IterationMetrics& back() const { return (*this)[size() - 1]; }
  std::vector<IterationMetrics> to_vector() const;

  class const_iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = IterationMetrics;
    using difference_type = std::ptrdiff_t;
    using pointer = const IterationMetrics*;
    using reference = const IterationMetrics&;
    const_iterator() = default;
    const_iterator(const MetricHistory* h, std::size_t i) : h_(h), i_(i) {}
    reference operator*() const { return (*h_)[i_]; }
    pointer operator->() const { return &(*h_)[i_]; }
    const_iterator& operator++() {
      ++i_;
      return *this;
    }
    const_iterator operator++(int) {
      const_iterator before = *this;
      ++i_;
      return before;
    }
    bool operator==(const const_iterator& o) const { return i_ == o.i_; }

   private:
    const MetricHistory* h_ = nullptr;
    std::size_t i_ = 0;
  };
  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, size()}; }

 private:
  std::vector<std::shared_ptr<const std::vector<IterationMetrics>>> full_;  // kChunk entries each
  std::vector<IterationMetrics> tail_;                                      // fewer than kChunk
};

}  // namespace es
