#include "ui/studio/rank_state.hpp"

#include <algorithm>
#include <numeric>

namespace es::studio {

void RankState::pick(const Snapshot& s, int k) {
  clear();
  if (!s.last || s.last->outcomes.rows() == 0) return;
  const Mat& o = s.last->outcomes;
  const Vec& r = s.last->rewards;
  k = std::clamp(k, 1, static_cast<int>(o.rows()));
  shown_ = FeedbackModel::diverse_subset(o, r, k);
  // Start from the reward order: the user then only has to fix what they disagree with.
  std::stable_sort(shown_.begin(), shown_.end(), [&](int a, int b) { return r[a] > r[b]; });
  iteration_ = s.iteration;
  space_ = s.outcome;
  outcomes_ = o;
}

void RankState::clear() {
  shown_.clear();
  iteration_ = -1;
  space_.clear();
  best_ = worst_ = -1;
  outcomes_.resize(0, 0);
}

bool RankState::stale(const Snapshot& s) const {
  return shown_.empty() || s.iteration != iteration_ || s.outcome != space_;
}

void RankState::move(int from, int to) {
  const int n = static_cast<int>(shown_.size());
  if (from < 0 || from >= n || to < 0 || to >= n || from == to) return;
  auto remap = [&](int p) {
    if (p == from) return to;
    if (from < to && p > from && p <= to) return p - 1;
    if (from > to && p >= to && p < from) return p + 1;
    return p;
  };
  best_ = best_ >= 0 ? remap(best_) : -1;
  worst_ = worst_ >= 0 ? remap(worst_) : -1;
  const int v = shown_[static_cast<std::size_t>(from)];
  shown_.erase(shown_.begin() + from);
  shown_.insert(shown_.begin() + to, v);
}

void RankState::mark_best(int pos) {
  best_ = pos;
  if (worst_ == pos) worst_ = -1;
}

void RankState::mark_worst(int pos) {
  worst_ = pos;
  if (best_ == pos) best_ = -1;
}

RankingEvent RankState::base() const {
  RankingEvent e;
  e.iteration = iteration_;
  e.outcome_space = space_;
  e.outcomes.resize(static_cast<Eigen::Index>(shown_.size()), outcomes_.cols());
  for (std::size_t i = 0; i < shown_.size(); ++i)
    e.outcomes.row(static_cast<Eigen::Index>(i)) = outcomes_.row(shown_[i]);
  return e;
}

RankingEvent RankState::order_event() const {
  RankingEvent e = base();
  e.kind = RankingEvent::Kind::kOrder;
  e.order.resize(shown_.size());
  std::iota(e.order.begin(), e.order.end(), 0);
  return e;
}

std::optional<RankingEvent> RankState::best_worst_event() const {
  if (best_ < 0 || worst_ < 0) return std::nullopt;
  RankingEvent e = base();
  e.kind = RankingEvent::Kind::kBestWorst;
  e.best = best_;
  e.worst = worst_;
  return e;
}

}  // namespace es::studio
