#pragma once
// The live window's part of a task's pictures: its row of the Scene panel (cameras, editing
// tools) and its picture of the active learner's snapshot, with the mouse handling that goes with
// it (edits, camera drags, clicks that pick a skill). Each task registers it from its own file in
// this folder, as ui/scenes/ registers what `export` and `figures` draw of it; the Scene panel
// (scene_panel.cpp) draws what is common and asks the active task's entry for the rest.
#include <functional>
#include <string>
#include <vector>

#include "engine/learning/session.hpp"
#include "ui/studio/view_canvas.hpp"

namespace es::studio {

struct AppState;

struct LiveScene {
  std::string task;  // a TaskEntry's name
  // The canvas the picture goes to: 2-D scenes antialias in their shaders and share `scene`;
  // a 3-D scene needs the multisampled `scene_3d`.
  ViewCanvas AppState::*canvas = nullptr;
  // Widgets after the panel's common ones (on the same line).
  std::function<void(AppState& st)> toolbar;
  // Called after the canvas image (last frame's picture) was placed with ImGui::Image, so that
  // ImGui::GetItemRectMin() is the picture's top-left: handles the mouse, then redraws the
  // canvas when due (ViewCanvas::due).
  std::function<void(AppState& st, const Snapshot& s, int width, int height)> view;
};

const std::vector<LiveScene>& live_scene_registry();
// The task's entry; for a task that registered none, one that says so in the panel.
const LiveScene& live_scene(const std::string& task);

}  // namespace es::studio
