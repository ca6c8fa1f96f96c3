#pragma once
// The app's side of skill libraries (engine/library, engine/rally; issue 14): a library
// collected from the active learner's last iterations, a skill picked by clicking an outcome, and
// rallies against a predicting opponent for table tennis. The work (rollouts, regressions,
// rallies) runs on worker threads through futures that the UI thread polls each frame and never
// waits on; the results are plain data the panels draw.
#include <deque>
#include <future>
#include <memory>
#include <optional>
#include <string>

#include "engine/learning/session.hpp"
#include "engine/library/skill_selection.hpp"
#include "engine/rally/rally.hpp"

namespace es::studio {

// A skill picked by its outcome, with the rollout that measured it (its trace for the scene).
struct PickedSkill {
  SelectionResult result;
  Rollout rollout;
  std::string outcome_space;
};

class SkillsState {
 public:
  // Iterations of samples kept (the library's "last iterations").
  static constexpr int kIterations = 10;

  // Takes the snapshot's samples if they are of an iteration not seen yet; forgets what it holds
  // when the task, its options or the outcome space changed, or the learner was reset.
  void collect(const Snapshot& s);
  int iterations() const { return static_cast<int>(sets_.size()); }
  int skills() const;
  // The library of what was collected, with the snapshot's policy; nullopt when empty.
  std::optional<SkillLibrary> library(const Snapshot& s) const;

  // Starts picking the skill for `target` (replacing a pick in flight is not allowed: false).
  bool pick(const Snapshot& s, const Vec& target, int refine);
  bool picking() const { return pick_job_.valid(); }
  const std::optional<PickedSkill>& picked() const { return picked_; }
  void clear_pick() { picked_.reset(); }

  // Starts a match for table tennis: false when busy or without a library.
  bool play(const Snapshot& s, const RallySettings& settings);
  bool playing() const { return rally_job_.valid(); }
  const std::optional<RallyResult>& rally() const { return rally_; }
  const RallySettings& rally_settings() const { return rally_settings_; }  // of the match shown
  // Rallies shown so far: the score runs up as they are revealed (reveal_rate per second).
  int revealed() const { return revealed_; }
  double reveal_rate = 20.0;

  // Polls the jobs (never blocks) and advances the reveal; returns an error message of a failed
  // job once, else "".
  std::string poll(double dt);

 private:
  struct Set {
    int iteration = 0;
    Mat theta, outcomes;
    Vec rewards;
  };
  std::deque<Set> sets_;
  std::string key_;  // task, options and outcome space the sets belong to
  // The last snapshot's task and outcome space, whose key key_ is (the task held, so never a new
  // one at a freed one's address).
  std::shared_ptr<const Task> keyed_task_;
  std::string keyed_outcome_;
  int last_iteration_ = -1;
  std::future<PickedSkill> pick_job_;
  std::optional<PickedSkill> picked_;
  std::future<RallyResult> rally_job_;
  std::optional<RallyResult> rally_;
  RallySettings rally_settings_, playing_settings_;
  double reveal_ = 0;
  int revealed_ = 0;
};

}  // namespace es::studio
