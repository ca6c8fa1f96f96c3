#include "ui/studio/scenes/live_scene.hpp"

#include <imgui.h>

#include "ui/studio/app_state.hpp"

namespace es::studio {

// Defined in each task's NAME_live_scene.cpp (they have no header: nothing else calls them).
void register_reacher_live_scene(std::vector<LiveScene>& entries);
void register_table_tennis_live_scene(std::vector<LiveScene>& entries);
void register_puck_live_scene(std::vector<LiveScene>& entries);

const std::vector<LiveScene>& live_scene_registry() {
  static const std::vector<LiveScene> entries = [] {
    std::vector<LiveScene> e;
    register_reacher_live_scene(e);
    register_table_tennis_live_scene(e);
    register_puck_live_scene(e);
    return e;
  }();
  return entries;
}

const LiveScene& live_scene(const std::string& task) {
  for (const auto& e : live_scene_registry()) {
    if (e.task == task) return e;
  }
  static const LiveScene none{"", &AppState::scene, [](AppState&) { ImGui::NewLine(); },
                              [](AppState&, const Snapshot& s, int, int) {
                                ImGui::SetCursorPos(ImVec2(12, 60));
                                ImGui::TextDisabled("task '%s' has no live scene (ui/studio/scenes/)",
                                                    s.config.task.c_str());
                              }};
  return none;
}

}  // namespace es::studio
