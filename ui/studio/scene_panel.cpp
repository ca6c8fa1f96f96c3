#include "ui/studio/scene_panel.hpp"

#include <imgui.h>

#include <algorithm>

#include "ui/studio/app_state.hpp"
#include "ui/studio/scenes/live_scene.hpp"

namespace es::studio {

void draw_scene_panel(AppState& st) {
  const Snapshot& s = *st.frame_snapshot;
  const LiveScene& scene = live_scene(s.config.task);
  ImGui::Begin("Scene");
  ImGui::Checkbox("all samples", &st.settings.overlay_samples);
  st.remember("overlay");
  ImGui::SameLine();
  ImGui::Checkbox("replay selected", &st.settings.replay);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70);
  ImGui::SliderFloat("speed", &st.settings.replay_speed, 0.1f, 3.0f, "%.1fx");
  ImGui::SameLine();
  scene.toolbar(st);
  st.replay_time += ImGui::GetIO().DeltaTime * st.settings.replay_speed;

  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const int w = std::max(64, static_cast<int>(avail.x)), h = std::max(64, static_cast<int>(avail.y));
  // The image goes first (the last finished picture, stretched to the panel while a resized one
  // is drawn) so that its rectangle is known for mouse handling; the picture is redrawn by the
  // task's view if anything changed.
  ViewCanvas& canvas = st.*scene.canvas;
  canvas.image(w, h);
  st.remember("scene");
  scene.view(st, s, w, h);
  ImGui::End();
}

}  // namespace es::studio
