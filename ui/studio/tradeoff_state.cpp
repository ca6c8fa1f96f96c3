#include "ui/studio/tradeoff_state.hpp"

#include <chrono>
#include <cstdio>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/sweep/sweep_directory.hpp"
#include "engine/sweep/sweep_hash.hpp"
#include "engine/sweep/sweep_merge.hpp"
#include "engine/sweep/sweep_plan.hpp"
#include "engine/sweep/sweep_runner.hpp"
#include "ui/data/run_data.hpp"
#include "ui/studio/async_draw.hpp"

namespace es::studio {
SweepPreset sweep_preset(const ExperimentConfig& live, const SweepRequest& r) {
  const nlohmann::json config = live.to_json();
  nlohmann::ordered_json base = nlohmann::ordered_json::object();
  for (auto it = config.begin(); it != config.end(); ++it) base[it.key()] = it.value();
  base.erase("threads");  // no result depends on it (make_plan drops it too)
  base.erase("beta");     // an axis
  base["iterations"] = r.iterations;
  base["trials"] = 1;
  nlohmann::ordered_json j;
  j["title"] = "Trade-off: " + live.task + ", " + live.outcome_space();
  j["note"] = "started in the app from the live learner's settings";
  j["base"] = base;
  j["axes"]["algorithm"] = {"reps", "empowered"};
  j["axes"]["beta"] = {
      {"from", r.beta_from}, {"to", r.beta_to}, {"count", r.beta_count}, {"scale", r.log_scale ? "log" : "linear"}};
  j["axes"]["seeds"] = r.seeds;
  return SweepPreset::parse(j, "the Trade-off panel's sweep");
}

std::filesystem::path sweep_dir_for(const std::filesystem::path& output_dir, const SweepPreset& preset) {
  const nlohmann::json key = {{"base", preset.base}, {"axes", make_plan(preset).preset_axes}};
  return output_dir / "sweeps" /
         (preset.base.value("task", std::string("sweep")) + "-" + hash_hex(fnv1a64(key.dump())).substr(0, 10));
}

TradeoffState::~TradeoffState() {
  stop_->store(true);
  // The futures' destructors wait: the runner for its current point (it stops before the next),
  // the merge and the load for one directory's files.
}

void TradeoffState::open(const std::filesystem::path& dir) {
  if (dir_ != dir) {
    front_.reset();
    hashes_.clear();
    finished_.clear();
    loaded_.reset();
    hovered = -1;
    markers.clear();
    ++generation_;
  }
  dir_ = dir;
  since_merge_ = 1e9;  // merge at the next poll
}

std::string TradeoffState::start(const SweepPreset& preset, const std::filesystem::path& path) {
  if (running()) return "a sweep is already running";
  try {
    const SweepDirectory dir(path);
    std::optional<SweepPlan> previous;
    if (std::filesystem::exists(dir.plan_file())) previous = dir.load_plan();
    const SweepPlan plan = make_plan(preset, previous ? &*previous : nullptr);
    std::filesystem::create_directories(dir.root());
    write_file_atomically(dir.plan_file(), plan.to_text());
    open(path);
    stop_ = std::make_shared<std::atomic<bool>>(false);
    run_job_ = std::async(std::launch::async, [dir, plan, stop = stop_] {
      RunOptions options;
      options.threads = 1;  // one point at a time on one thread: the live learner keeps its cores
      options.stop = stop.get();
      const RunSummary s = run_shard(dir, plan, options);
      std::string text = std::to_string(s.ran) + " point" + (s.ran == 1 ? "" : "s") + " run, " +
                         std::to_string(s.skipped) + " already finished";
      if (stop->load()) text += "; cancelled (run it again to resume)";
      if (!s.failures.empty()) text += "; " + std::to_string(s.failures.size()) + " failed: " + s.failures.front();
      return text;
    });
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

bool TradeoffState::load(int setting) {
  if (loading() || !front_ || !dir_ || setting < 0 || setting >= static_cast<int>(front_->settings.size())) {
    return false;
  }
  const ui::FrontSetting& s = front_->settings[static_cast<std::size_t>(setting)];
  const SweepDirectory dir(*dir_);
  std::optional<std::filesystem::path> run;
  int seed_index = 0;
  for (std::size_t k = 0; k < s.ids.size(); ++k) {
    if (s.ids[k] >= hashes_.size() || !finished_[s.ids[k]]) continue;
    run = dir.point_dir(hashes_[s.ids[k]]);  // a finished point is never removed
    seed_index = static_cast<int>(k);
    break;
  }
  if (!run) return false;
  std::string label = s.algorithm;
  if (s.beta) label += ", \u03b2 = " + ui::beta_text(*s.beta);
  label += ", seed " + std::to_string(seed_index);
  load_job_ = std::async(std::launch::async, [run = *run, label, setting] {
    const ui::RunData d = ui::load_run(run);
    if (d.trials.empty()) throw InputError("'" + run.string() + "' has no samples");
    LoadedPoint p;
    p.setting = setting;
    p.dir = run;
    p.label = label;
    p.task = d.task;
    p.outcome_space = d.outcome_space;
    p.outcomes = d.trials.front().outcome;
    p.rewards = d.trials.front().reward;
    return p;
  });
  return true;
}

std::string TradeoffState::poll(double dt, std::string* note) {
  std::string error;
  since_merge_ += dt;
  try {
    if (job_ready(run_job_)) {
      const std::string summary = run_job_.get();
      if (note) *note = "sweep " + (dir_ ? dir_->string() : std::string()) + ": " + summary;
      merge_wanted_ = true;
    }
  } catch (const std::exception& e) {
    error = std::string("the sweep failed: ") + e.what();
    merge_wanted_ = true;
  }
  try {
    if (job_ready(merge_job_)) {
      Merged m = merge_job_.get();
      if (dir_ && m.dir == *dir_) {
        front_ = std::move(m.front);
        hashes_ = std::move(m.hashes);
        finished_ = std::move(m.finished);
        ++generation_;
      }
    }
  } catch (const std::exception& e) {
    error = std::string("reading the sweep failed: ") + e.what();
  }
  try {
    if (job_ready(load_job_)) loaded_ = load_job_.get();
  } catch (const std::exception& e) {
    error = std::string("loading the point's samples failed: ") + e.what();
  }
  if (dir_ && !merge_job_.valid() && (since_merge_ >= refresh_seconds || merge_wanted_)) {
    since_merge_ = 0;
    merge_wanted_ = false;
    merge_job_ = std::async(std::launch::async, [path = *dir_] {
      const SweepDirectory dir(path);
      if (!std::filesystem::is_regular_file(dir.plan_file())) {
        throw InputError(path.string() + " is not a sweep directory (no plan.json)");
      }
      const SweepPlan plan = dir.load_plan();
      const SweepMerge merged = merge_sweep(dir, plan);
      Merged m;
      m.dir = path;
      m.front = ui::front_data(plan, merged.front, (path / "front.json").string());
      const auto finished = dir.finished();
      for (const auto& p : plan.points) {
        m.hashes.push_back(p.hash);
        m.finished.push_back(finished.count(p.hash) > 0);
      }
      return m;
    });
  }
  // A directory that cannot be read is not re-read every second: open it again.
  if (!error.empty() && error.rfind("reading", 0) == 0 && !running()) dir_.reset();
  return error;
}

}  // namespace es::studio
