#include <imgui.h>

#include <optional>

#include "ui/studio/app_state.hpp"
#include "ui/studio/scenes/live_scene.hpp"
#include "ui/studio/scenes/scene_overlays.hpp"
#include "ui/studio/skills_panel.hpp"
#include "ui/studio/snapshot_views.hpp"
#include "ui/views/puck_view.hpp"

// The puck-shooting task in the live window: the table from above with every sample's puck path
// and resting place, the selected (or picked) rollout replayed (arm, paddle, puck); with the
// final-position outcome, a click on the table picks a skill whose puck stops there.
namespace es::studio {

namespace {

void puck_toolbar(AppState&) {
  ImGui::NewLine();
}

void puck_scene_view(AppState& st, const Snapshot& s, int w, int h) {
  // Puck traces are long (the slide: up to 700 steps): the replay and the camera read them in
  // place, and the picture copies them on the picture thread.
  const auto& picked = st.skills.picked();
  const auto* picked_trace = picked ? trace_as<PuckTrace>(picked->rollout) : nullptr;
  std::vector<const PuckTrace*> traces = snapshot_trace_pointers<PuckTrace>(s);
  if (picked_trace) traces.push_back(picked_trace);
  const int sel = replayed_sample(st, static_cast<int>(traces.size()), picked_trace != nullptr);
  const PuckTrace* replayed = sel >= 0 ? traces[static_cast<std::size_t>(sel)] : nullptr;
  const bool show_paths = st.settings.overlay_samples;
  const int animated = st.settings.replay || !show_paths || picked_trace ? sel : -1;
  const int step = replayed ? replay_step(st, static_cast<int>(replayed->puck.size()), replayed->dt) : -1;

  const ui::Rect panel{0, 0, static_cast<float>(w), static_cast<float>(h)};
  const ui::Camera2D cam = ui::PuckView::table_camera(traces.empty() ? nullptr : traces.front(), panel);
  if (ImGui::IsItemHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && scene_outcomes(s)) {
    const ImVec2 origin = ImGui::GetItemRectMin(), mouse = ImGui::GetIO().MousePos;
    request_pick(st, s, cam.to_world(Eigen::Vector2f(mouse.x - origin.x, mouse.y - origin.y)));
  }

  Key key;
  key.add(w).add(h).add(show_paths).add(animated).add(picked_trace);
  key.add(static_cast<const void*>(sweep_points_in_plane(st, s)));
  // The replay advances at the live redraw rate (as data), not in every frame.
  const std::uint64_t data = Key().add(&s).add(step).value();
  if (st.scene.due(key.value(), data, w, h, st.time, st.live_redraw_interval)) {
    std::optional<PuckTrace> picked_copy;
    if (picked_trace) picked_copy = *picked_trace;
    auto draw = [snapshot = shared_snapshot(st, s), picked = std::move(picked_copy), show_paths, animated, step, cam,
                 panel](ui::DrawList& dl) {
      ui::PuckSceneData d = snapshot_scene<ui::PuckSceneData, PuckTrace>(*snapshot);
      if (picked) d.samples.push_back(*picked);
      d.show_paths = show_paths;
      d.animated = animated;
      d.step = step;
      ui::PuckView::draw(dl, d, cam, panel);
    };
    finish_plane_scene(st, s, std::move(draw), cam, 6.0f, st.scene, w, h, key.value(), data);
  }
}

}  // namespace

void register_puck_live_scene(std::vector<LiveScene>& entries) {
  entries.push_back({"puck", &AppState::scene, puck_toolbar, puck_scene_view});
}

}  // namespace es::studio
