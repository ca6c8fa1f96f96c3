#pragma once
// The "rank" view's state: a few outcome-diverse samples of one iteration that the user puts in
// order (best first) or marks best and worst. Pure data, no ImGui, so tests can check the
// events it produces. The engine's FeedbackModel does everything else with them.
#include <optional>
#include <vector>

#include "engine/feedback/feedback_model.hpp"
#include "engine/learning/session.hpp"

namespace es::studio {

class RankState {
 public:
  // Picks `k` samples of the snapshot's last iteration (FeedbackModel::diverse_subset), shown
  // best reward first. Clears marks. Does nothing without samples.
  void pick(const Snapshot& s, int k);
  void clear();
  bool empty() const { return shown_.empty(); }
  // True when the set belongs to another iteration or outcome space than `s` (then pick again).
  bool stale(const Snapshot& s) const;

  const std::vector<int>& shown() const { return shown_; }  // sample indices, current order
  int iteration() const { return iteration_; }
  // Moves the entry at position `from` to position `to` (drag and drop).
  void move(int from, int to);
  // Marks (positions in shown()); marking the same entry both ways moves the other mark off.
  void mark_best(int pos);
  void mark_worst(int pos);
  int best() const { return best_; }
  int worst() const { return worst_; }

  // The confirmed order as an event (rows of outcomes in shown order, so order = 0..k-1).
  RankingEvent order_event() const;
  // Best and worst, if both are marked.
  std::optional<RankingEvent> best_worst_event() const;

 private:
  RankingEvent base() const;

  Mat outcomes_;  // the iteration's outcomes (the snapshot may be replaced meanwhile)
  std::vector<int> shown_;
  int iteration_ = -1;
  std::string space_;
  int best_ = -1, worst_ = -1;
};

}  // namespace es::studio
