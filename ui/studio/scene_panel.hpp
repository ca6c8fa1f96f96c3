#pragma once
#include "ui/studio/app_state.hpp"

namespace es::studio {
// The scene viewport: the active learner's samples drawn by the renderer into its frame target
// (all overlaid, the selected one replayed), and mouse editing of the reacher's obstacles and
// target or orbiting the table tennis camera.
void draw_scene_panel(AppState& st);
}  // namespace es::studio
