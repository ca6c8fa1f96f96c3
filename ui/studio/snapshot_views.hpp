#pragma once
// Snapshot -> view data for the renderer's views (the live counterpart of ui/data/scenes, which
// does the same for run directories). Pure functions of the immutable snapshot.
#include <string>
#include <vector>

#include "engine/learning/session.hpp"
#include "ui/views/curves_view.hpp"
#include "ui/views/outcome_view.hpp"

namespace es::studio {

// "REPS: iteration 12": the learner and the iteration the snapshot shows.
std::string snapshot_title(const Snapshot& s);
// The traces of the task's type of the latest traced iteration (the last one while paused), read
// in place (each task's live scene in ui/studio/scenes/ asks for its own, every frame).
template <class Trace>
std::vector<const Trace*> snapshot_trace_pointers(const Snapshot& s) {
  std::vector<const Trace*> out;
  if (!s.traced) return out;
  for (const Rollout& r : s.traced->rollouts) {
    if (const Trace* t = trace_as<Trace>(r)) out.push_back(t);
  }
  return out;
}
// Copies of them, for a picture's scene data; empty before the first iteration.
template <class Trace>
std::vector<Trace> snapshot_traces(const Snapshot& s) {
  std::vector<Trace> out;
  for (const Trace* t : snapshot_trace_pointers<Trace>(s)) out.push_back(*t);
  return out;
}
// A task's scene data (samples of its trace type, a title) from the snapshot.
template <class SceneData, class Trace>
SceneData snapshot_scene(const Snapshot& s) {
  SceneData d;
  d.samples = snapshot_traces<Trace>(s);
  d.title = snapshot_title(s);
  return d;
}
ui::OutcomeViewData outcome_data(const Snapshot& s);
// Overlaid curves of several learners (one series each, no spread: one trial per learner).
ui::CurvesData curves_data(const std::vector<std::shared_ptr<const Snapshot>>& learners);
// The density view's part of the last update; none for REPS, MORE or before the first update.
std::optional<ui::LastUpdate> last_update(const Snapshot& s);

}  // namespace es::studio
