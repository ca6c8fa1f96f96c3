#pragma once
// The app's learners: one, or two to four in compare mode, each its own LearningSession
// (thread) on the same task, task options and seed, differing in algorithm, beta, epsilon.
// Commands that must keep the learners comparable (task options, outcome space, samples, seed,
// pause, step, reset, rate cap) go to all of them; the others to the active learner only.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/learning/session.hpp"
#include "ui/draw/color.hpp"

namespace es::studio {

struct Learner {
  std::unique_ptr<LearningSession> session;
  ui::Color color;
  // What the UI shows (see LearnerSet::view): the session's snapshot, or a copy of it that keeps
  // the previous snapshot's samples.
  std::shared_ptr<const Snapshot> raw, shown;
};

class LearnerSet {
 public:
  static constexpr int kMaxLearners = 4;

  explicit LearnerSet(ExperimentConfig config, bool start_paused = false);

  int size() const { return static_cast<int>(learners_.size()); }
  LearningSession& at(int i) { return *learners_[static_cast<std::size_t>(i)].session; }
  const LearningSession& at(int i) const { return *learners_[static_cast<std::size_t>(i)].session; }
  ui::Color color(int i) const { return learners_[static_cast<std::size_t>(i)].color; }
  int active_index() const { return active_; }
  void set_active(int i);
  LearningSession& active() { return at(active_); }
  // The snapshot to draw for learner i. A command applied while paused publishes a snapshot
  // without samples (`last` empty); the iteration's samples are still the latest, so the view
  // keeps them unless the learner was reset or its outcome space changed. UI thread only.
  std::shared_ptr<const Snapshot> view(int i);
  std::shared_ptr<const Snapshot> active_snapshot() { return view(active_); }
  // The snapshots view() stopped showing since the last call. The UI thread hands them to the
  // picture thread (PictureThread::release) rather than free a table tennis iteration's traces
  // itself; dropping them here is as correct, only slower.
  std::vector<std::shared_ptr<const void>> take_retired() { return std::exchange(retired_, {}); }

  // A new learner on the same task and seed (a copy of the active one's configuration with
  // `algorithm` and `beta`); every learner restarts so their curves line up. False at the cap.
  bool add(const std::string& algorithm, double beta);
  void remove(int i);  // keeps at least one
  // A different task rebuilds every learner from scratch (a session cannot change its task).
  void set_task(const std::string& task);
  // Replaces the active learner with one built from `session` (loading a file).
  void replace_active(std::unique_ptr<LearningSession> session);

  // Shared commands.
  void set_task_options(const nlohmann::json& options);
  void set_outcome(const std::string& name);
  void set_samples(int samples);
  void set_paused(bool paused);
  void set_rate_limit(double per_second);
  void step();
  void reset(std::uint64_t seed);

  // A label for legends: "empowered, β = 1000".
  static std::string label(const ExperimentConfig& c);

 private:
  std::unique_ptr<LearningSession> make(ExperimentConfig c) const;

  std::vector<Learner> learners_;
  int active_ = 0;
  bool paused_ = false;
  double rate_ = 0.0;
  std::vector<std::shared_ptr<const void>> retired_;
};

}  // namespace es::studio
