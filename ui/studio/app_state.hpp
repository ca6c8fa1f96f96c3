#pragma once
// Everything the panels share for one window: the settings (how things are shown), the
// learners (what is learned), and the UI's own state (selection, edits, pictures, log).
// Panels are free functions over this struct, one file each.
#include <imgui.h>

#include <deque>
#include <filesystem>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "ui/draw/camera.hpp"
#include "ui/draw/debug_draw.hpp"
#include "ui/studio/app_settings.hpp"
#include "ui/studio/async_draw.hpp"
#include "ui/studio/learner_set.hpp"
#include "ui/studio/picture_thread.hpp"
#include "ui/studio/rank_state.hpp"
#include "ui/studio/reacher_editor.hpp"
#include "ui/studio/skills_state.hpp"
#include "ui/studio/tradeoff_state.hpp"
#include "ui/studio/view_canvas.hpp"

namespace es::studio {

// Values the user set that the learner has not applied yet: shown instead of the snapshot's
// so that a slider does not jump back while an iteration is still running.
struct Requested {
  std::optional<double> beta, epsilon, alpha;
  std::optional<int> samples;
  std::optional<std::string> outcome, algorithm;
  void settle(const Snapshot& s);  // drops what the snapshot already shows
};

struct WidgetRect {
  ImVec2 min, max;
  ImVec2 center() const { return {(min.x + max.x) / 2, (min.y + max.y) / 2}; }
};

struct LogLine {
  std::string text;
  bool error = false;
  bool warning = false;  // the learners' own warnings (numerics), not failed actions
  int repeats = 1;       // the same line again and again (a warning every iteration) is one line
};

struct AppState {
  AppState(ExperimentConfig config, bool start_paused, AppSettings s,
           PictureThread::ContextFactory picture_context = {});

  AppSettings settings;
  LearnerSet learners;
  std::map<const LearningSession*, Requested> requested;
  std::uint64_t seed = 1;
  bool paused = false;

  // Pictures (need the GL context the app was created in), drawn on the picture thread when
  // the platform gave it a context (ui/studio/picture_thread.hpp), else here.
  std::unique_ptr<PictureThread> pictures;
  bool pictures_failure_shown = false;
  std::unique_ptr<ui::DebugDraw> debug_draw;
  // Every picture is drawn with one sample: lines, points and text antialias in their shaders,
  // and MSAA for the 3-D scene's mesh edges made its redraw 8x slower on the UI thread
  // under llvmpipe (about 50 against 6 ms of calling-thread work per redraw, measured).
  ViewCanvas scene{1}, scene_3d{1}, outcomes{1}, curves{1};
  AsyncDrawList outcomes_job;  // declared after the canvases: joined before they go
  // Pictures are redrawn for new snapshots at most this often (see ViewCanvas::due).
  double live_redraw_interval = 1.0 / 15.0;
  // The views that change once per iteration (outcomes, curves) while nobody touches the window
  // (App::set_idle): twice a second is enough to watch learning, and the outcome density is the
  // costliest picture (30-40 ms); the scene keeps its rate for the replay.
  double idle_redraw_interval = 0.5;
  bool idle = false;
  double data_redraw_interval() const { return idle ? idle_redraw_interval : live_redraw_interval; }
  double time = 0.0;  // seconds of UI time (sum of ImGui's DeltaTime)
  // Of the views that change once per iteration (outcomes, curves, trade-off) at most one is
  // redrawn for new data per frame, so costs do not pile up in one frame. The scene is not one of
  // them: its replay redraws it at its own rate, in every frame at the idle pace, and when it
  // took this turn too the curves of an idle learning window were never redrawn (stopped at
  // iteration 11 of 108 on table tennis). Its pictures are drawn on the picture thread and shown
  // one new picture a frame in turn (picture_turns.hpp) like the others'.
  bool data_redraw_done = false;
  // The snapshots the panels show, one per learner, taken together at most every
  // live_redraw_interval (App::frame); frame_snapshot is the active learner's.
  std::shared_ptr<const Snapshot> frame_snapshot;
  std::vector<std::shared_ptr<const Snapshot>> shown;
  std::vector<const LearningSession*> shown_sessions;  // whose each one is
  double shown_at = 0.0;
  // Learner k's shown snapshot; its latest view if it is not the learner shown last (added,
  // removed or replaced since, in this frame).
  std::shared_ptr<const Snapshot> shown_snapshot(int k);

  // Scene interaction
  ReacherEditor editor;
  ui::OrbitCamera orbit;
  bool orbit_initialised = false;
  int selected_sample = 0;
  double replay_time = 0.0;  // seconds into the selected rollout

  // Skill library, picking by outcome, rallies (skills_panel.hpp)
  SkillsState skills;
  bool show_skills_tab = false;  // bring the Samples panel's Skills tab forward next frame
  int pick_refine = 0;           // rollouts of the refining search (0: the estimate only)
  int rally_chooser = 2, rally_opponent = 0, rally_count = 200;

  // Sweeps: the Plots panel's Trade-off tab (tradeoff_panel.hpp)
  TradeoffState tradeoff;
  SweepRequest sweep_request;
  std::string sweep_open_path;
  ViewCanvas tradeoff_canvas{1};
  AsyncDrawList tradeoff_job;                                      // after its canvas: joined before it goes
  std::shared_ptr<std::vector<Eigen::Vector2f>> tradeoff_markers;  // the picture in flight's
  std::string tradeoff_tooltip;    // this frame's, for tests ("" when no point is under the mouse)
  bool show_tradeoff_tab = false;  // bring the Plots panel's Trade-off tab forward next frame

  // Feedback
  RankState rank;
  int rank_drag_from = -1;

  // Files
  std::string session_path = "out/app/session.json";
  std::string export_dir = "out/app/run";
  std::optional<std::filesystem::path> window_screenshot;  // requested; the platform takes it
  // Saves happen on the learner thread at its next safe point; polled each frame, never waited on.
  std::vector<std::pair<std::string, std::future<std::string>>> pending_saves;

  std::deque<LogLine> log;
  std::map<const LearningSession*, const Snapshot*> seen;  // snapshots whose messages are logged
  std::map<std::string, WidgetRect> widgets;               // last frame's rectangles, for tests
  // The status line's frame time: the mean of the frames of the last half second (App::set_frame_time).
  double frame_ms = 0.0, frame_ms_sum = 0.0, frame_ms_at = 0.0;
  double redraw_ms[3] = {};  // scene, outcomes, plots: their last redraw's cost, taken with frame_ms
  int frame_ms_count = 0;
  bool quit = false;

  Requested& requested_for(const LearningSession& s) { return requested[&s]; }
  void message(std::string text, bool error = false);
  void warning(std::string text);
  // Records the last item's rectangle under `name`.
  void remember(const std::string& name);
};

}  // namespace es::studio
