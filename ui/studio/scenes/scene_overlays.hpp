#pragma once
// What every task's live scene draws the same way: the replay of the selected (or picked)
// sample, the picked skill's requested and achieved outcome, and the Trade-off tab's loaded
// sweep point, where outcomes are points of the scene's plane.
#include <cstdint>
#include <functional>
#include <memory>

#include "engine/learning/session.hpp"
#include "ui/draw/draw_list.hpp"
#include "ui/studio/app_state.hpp"

namespace es::studio {

inline constexpr ui::Color kSelectionColor = ui::Color::rgb(0xff7f0e);

// The sample the scene animates among `n`: the picked skill (appended last) or the selected
// sample; -1 when there is none.
int replayed_sample(const AppState& st, int n, bool picked);
// The replay's step into a rollout of `steps` steps of `dt` seconds (-1: no replay), looping
// with a short rest.
int replay_step(AppState& st, int steps, double dt);

// The picked skill's requested outcome (ring) and achieved one (dot) are points of the scene's
// plane: 2-D outcomes in metres.
bool pick_in_plane(const AppState& st, const Snapshot& s);
void draw_pick_marks(ui::DrawList& dl, const PickedSkill& p, float pixel);

// The Trade-off tab's loaded sweep point, when it is of this task and outcome space and its
// outcomes are points of the scene's plane; null otherwise.
const LoadedPoint* sweep_points_in_plane(const AppState& st, const Snapshot& s);
// Its outcomes as purple dots, as in the Outcomes view (into the current 2-D layer).
void draw_sweep_points(ui::DrawList& dl, const Mat& outcomes, float size);

// The end of a 2-D scene's redraw: `draw_task` (the task's picture; it must own or share
// immutably what it reads, it runs on the picture thread) and the overlays every plane scene
// shares (the picked skill's marks, the sweep point's dots of `sweep_dot` pixels) in `cam`'s
// plane, rendered into `canvas`.
void finish_plane_scene(AppState& st, const Snapshot& s, std::function<void(ui::DrawList&)> draw_task,
                        const ui::Camera2D& cam, float sweep_dot, ViewCanvas& canvas, int width, int height,
                        std::uint64_t key, std::uint64_t data);
// The snapshot `s` as a shared pointer the picture thread may keep: the frame's (no copy) when
// `s` is it.
std::shared_ptr<const Snapshot> shared_snapshot(const AppState& st, const Snapshot& s);

}  // namespace es::studio
