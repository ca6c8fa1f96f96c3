#pragma once
// The app's side of sweeps (engine/sweep; issue 13's Trade-off panel): a sweep directory opened
// or started from the live learner's settings, its front re-merged as points finish, and one
// point's final samples loaded to be shown beside the live learner. Everything that touches the
// file system or runs a point happens on worker threads through futures that the UI thread polls
// each frame and never waits on; the results are plain data the panels draw.
#include <atomic>
#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/types.hpp"
#include "engine/learning/experiment_config.hpp"
#include "engine/sweep/sweep_preset.hpp"
#include "ui/export/front_figure.hpp"

namespace es::studio {

// A small sweep around the live learner: REPS once per seed as the reference, Empowered Skills at
// `beta_count` betas from `beta_from` to `beta_to` (paper units), `seeds` seeds, `iterations`
// iterations, one trial; every other key is the learner's.
struct SweepRequest {
  double beta_from = 10, beta_to = 10000;
  int beta_count = 4;  // at least 2 (a range's ends)
  bool log_scale = true;
  int seeds = 2;
  int iterations = 10;
};

// The preset of a request (parsed, so validated); throws InputError.
SweepPreset sweep_preset(const ExperimentConfig& live, const SweepRequest& r);
// Where the app puts that sweep: OUT/sweeps/<task>-<first 10 hex digits of the preset's hash>, so
// that the same request again resumes the same directory.
std::filesystem::path sweep_dir_for(const std::filesystem::path& output_dir, const SweepPreset& preset);

// A finished point's final samples (its run directory, the first trial's last iteration).
struct LoadedPoint {
  int setting = -1;  // index into the front's settings
  std::filesystem::path dir;
  std::string label, task, outcome_space;
  Mat outcomes;  // N x d
  Vec rewards;
};

class TradeoffState {
 public:
  // The front is re-merged this often while a sweep is open (also when it is not ours: another
  // process may be running it).
  double refresh_seconds = 1.0;

  // Cancels a running sweep and waits for its current point (the app is closing).
  ~TradeoffState();

  // Shows DIR (plan.json and points/); what is wrong with it arrives as poll's error.
  void open(const std::filesystem::path& dir);
  // Plans `preset` into `dir` (an existing plan is extended: its finished points are skipped) and
  // runs the missing points with run_shard on one worker thread, one point at a time on one
  // thread, so that the live learner keeps its cores; "" or the error.
  std::string start(const SweepPreset& preset, const std::filesystem::path& dir);
  // No new point starts; the one running is finished and written, so the directory resumes.
  void cancel() { stop_->store(true); }
  bool running() const { return run_job_.valid(); }
  bool cancelling() const { return running() && stop_->load(); }

  const std::optional<std::filesystem::path>& dir() const { return dir_; }
  // The latest merge: nullopt until the first one is in.
  const std::optional<ui::FrontData>& front() const { return front_; }
  int points() const { return front_ ? front_->points : 0; }
  int done() const { return front_ ? front_->done : 0; }
  // Bumped whenever a new merge arrives (the picture redraws).
  std::uint64_t generation() const { return generation_; }

  // Starts loading a setting's first finished seed; false when busy or it has none.
  bool load(int setting);
  bool loading() const { return load_job_.valid(); }
  const std::optional<LoadedPoint>& loaded() const { return loaded_; }
  void clear_loaded() { loaded_.reset(); }

  // Polls the jobs (never blocks) and starts a merge when one is due; returns the error of a failed
  // job once ("" otherwise) and puts a finished run's summary in `note`.
  std::string poll(double dt, std::string* note = nullptr);

  // The panel's: the setting under the mouse, and where the picture last put each marker.
  int hovered = -1;
  std::vector<Eigen::Vector2f> markers;

 private:
  struct Merged {
    std::filesystem::path dir;  // a merge of a directory since replaced by open() is dropped
    ui::FrontData front;
    std::vector<std::string> hashes;  // by plan id
    std::vector<bool> finished;       // by plan id, when merged
  };
  std::optional<std::filesystem::path> dir_;
  std::optional<ui::FrontData> front_;
  std::vector<std::string> hashes_;
  std::vector<bool> finished_;
  std::uint64_t generation_ = 0;
  double since_merge_ = 1e9;
  bool merge_wanted_ = false;  // one more merge once the running sweep is done
  std::future<Merged> merge_job_;
  std::shared_ptr<std::atomic<bool>> stop_ = std::make_shared<std::atomic<bool>>(false);
  std::future<std::string> run_job_;  // the runner's summary
  std::future<LoadedPoint> load_job_;
  std::optional<LoadedPoint> loaded_;
};

}  // namespace es::studio
