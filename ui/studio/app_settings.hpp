#pragma once
// What the user chose about how things are shown, kept apart from the learning state (after
// Box2D's samples: Settings vs. Sample). Nothing here changes what a learner computes; the
// learners' own settings (beta, epsilon, ...) live in their sessions and are read from snapshots.
#include <string>

namespace es::studio {

enum class SceneTool { kSelect, kAddCircle, kAddBox, kMoveTarget };
enum class HeatmapMode { kDensity, kUtility, kNone };
enum class TableTennisCamera { kOrbit, kTop, kRally };  // kRally: the top view with the match

struct AppSettings {
  // Scene
  bool overlay_samples = true;  // all samples' final configurations / ball paths
  bool replay = true;           // animate the selected sample
  float replay_speed = 1.0f;    // x real time
  SceneTool tool = SceneTool::kSelect;
  TableTennisCamera tt_camera = TableTennisCamera::kOrbit;
  // Outcome view
  HeatmapMode heatmap = HeatmapMode::kDensity;
  bool show_compare_outcomes = true;  // other learners' outcomes in their colours
  // Ranking
  int rank_count = 6;  // 5..10 outcome-diverse samples
  // Learning pace shared by all learners
  float rate_cap = 0.0f;  // iterations per second, 0 = as fast as possible
  // Window
  bool show_frame_stats = true;        // off in golden tests: timings differ run to run
  std::string output_dir = "out/app";  // screenshots and exports
};

}  // namespace es::studio
