#include <imgui.h>

#include <algorithm>
#include <optional>

#include "ui/studio/app_state.hpp"
#include "ui/studio/scenes/live_scene.hpp"
#include "ui/studio/scenes/scene_overlays.hpp"
#include "ui/studio/skills_panel.hpp"
#include "ui/studio/snapshot_views.hpp"
#include "ui/views/reacher_view.hpp"

// The reacher in the live window: every sample's arm over the workspace, the selected (or
// picked) one replayed, and the workspace editor: obstacles added, dragged and deleted, the
// target moved; a click on empty workspace with the drag tool picks a skill reaching there.
namespace es::studio {

namespace {

void reacher_toolbar(AppState& st) {
  ImGui::NewLine();  // the editing tools get their own row at 1280 x 720
  ImGui::TextDisabled("edit:");
  ImGui::SameLine();
  auto tool = [&](const char* label, SceneTool t, const char* name) {
    if (ImGui::RadioButton(label, st.settings.tool == t)) st.settings.tool = t;
    st.remember(name);
    ImGui::SameLine();
  };
  tool("drag", SceneTool::kSelect, "tool_select");
  tool("+ circle", SceneTool::kAddCircle, "tool_circle");
  tool("+ box", SceneTool::kAddBox, "tool_box");
  tool("target", SceneTool::kMoveTarget, "tool_target");
  ImGui::BeginDisabled(st.editor.selected() < 0);
  if (ImGui::SmallButton("delete")) {
    if (auto o = st.editor.remove(st.editor.selected())) st.learners.set_task_options(*o);
  }
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip("Delete the selected obstacle (or right-click it, or press Delete)");
  }
}

// Keeps the view still while the target is dragged: the camera is fitted with the default
// target, not the edited one.
ui::Camera2D reacher_camera(const ReacherTrace* first, const ui::Rect& panel) {
  ui::ReacherSceneData fit;
  if (first) {
    fit.samples.push_back(*first);
    fit.samples[0].target = Eigen::Vector2d(4.5, 0.0);
  }
  return ui::ReacherView::default_camera(fit, panel);
}

void draw_selection(ui::DrawList& dl, const ui::Camera2D& cam, const ReacherEditor& ed) {
  dl.begin_layer(cam.transform(), cam.viewport);
  const int i = ed.selected();
  if (i < 0 || i >= static_cast<int>(ed.obstacles().size())) return;
  const ReacherObstacle& o = ed.obstacles()[static_cast<std::size_t>(i)];
  const float px = static_cast<float>(1.0 / cam.pixels_per_unit.x());
  const Eigen::Vector2f c = o.center.cast<float>();
  if (o.shape == ReacherObstacle::Shape::kCircle) {
    dl.circle_outline(c, static_cast<float>(o.radius) + 4 * px, kSelectionColor, 2.5f);
  } else {
    const float r = static_cast<float>(o.half_extents.norm()) + 4 * px;
    dl.circle_outline(c, r, kSelectionColor, 2.0f);
  }
}

void reacher_scene_view(AppState& st, const Snapshot& s, int w, int h) {
  st.editor.sync(s.task ? s.task->options() : nlohmann::json());
  // The traces are read in place here; the picture copies them on the picture thread.
  std::vector<const ReacherTrace*> traces = snapshot_trace_pointers<ReacherTrace>(s);
  // A picked skill replays in place of the selected sample.
  const auto& picked = st.skills.picked();
  const auto* picked_trace = picked ? trace_as<ReacherTrace>(picked->rollout) : nullptr;
  if (picked_trace) traces.push_back(picked_trace);
  const int sel = replayed_sample(st, static_cast<int>(traces.size()), picked_trace != nullptr);
  const ReacherTrace* replayed = sel >= 0 ? traces[static_cast<std::size_t>(sel)] : nullptr;
  const int step = replayed ? replay_step(st, static_cast<int>(replayed->joints.size()), replayed->dt) : -1;
  const bool overlay_final = st.settings.overlay_samples;
  const int animated = st.settings.replay || !st.settings.overlay_samples ? sel : -1;

  const ui::Rect panel{0, 0, static_cast<float>(w), static_cast<float>(h)};
  const ui::Camera2D cam = reacher_camera(traces.empty() ? nullptr : traces.front(), panel);

  // Mouse: the image was just placed; its top-left is the panel's origin.
  const ImVec2 origin = ImGui::GetItemRectMin();
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const Eigen::Vector2d world = cam.to_world(Eigen::Vector2f(mouse.x - origin.x, mouse.y - origin.y));
  const double tol = 4.0 / cam.pixels_per_unit.x();
  if (ImGui::IsItemHovered()) {
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
      // With the drag tool, a click on no obstacle and not on the target asks for a skill whose
      // outcome (a joint position) lands there.
      const bool pick = st.settings.tool == SceneTool::kSelect && st.editor.hit(world, tol) == ReacherEditor::kNone &&
                        scene_outcomes(s);
      if (auto o = st.editor.press(world, st.settings.tool, tol)) st.learners.set_task_options(*o);
      if (pick) request_pick(st, s, world);
    }
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
      if (auto o = st.editor.remove(st.editor.hit(world, tol))) st.learners.set_task_options(*o);
    }
    if (st.editor.hit(world, tol) != ReacherEditor::kNone) ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
  }
  if (st.editor.dragging()) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      st.editor.drag(world);
    } else if (auto o = st.editor.release()) {
      st.learners.set_task_options(*o);
    }
  }
  if (ImGui::IsWindowFocused() && st.editor.selected() >= 0 &&
      ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete))) {
    if (auto o = st.editor.remove(st.editor.selected())) st.learners.set_task_options(*o);
  }

  Key key;
  key.add(w).add(h).add(overlay_final).add(animated).add(st.editor.selected());
  key.add(st.editor.target()).add(picked_trace);
  // A sweep point's final outcomes (the Trade-off tab), where they are points of the scene's plane.
  key.add(static_cast<const void*>(sweep_points_in_plane(st, s)));
  for (const auto& o : st.editor.obstacles()) key.add(o.center);
  // The replay advances at the live redraw rate (as data), not in every frame.
  const std::uint64_t data = Key().add(&s).add(step).value();
  if (st.scene.due(key.value(), data, w, h, st.time, st.live_redraw_interval)) {
    std::optional<ReacherTrace> picked_copy;
    if (picked_trace) picked_copy = *picked_trace;
    auto draw = [snapshot = shared_snapshot(st, s), picked = std::move(picked_copy), editor = st.editor, overlay_final,
                 animated, step, cam, panel](ui::DrawList& dl) {
      ui::ReacherSceneData d = snapshot_scene<ui::ReacherSceneData, ReacherTrace>(*snapshot);
      if (picked) d.samples.push_back(*picked);
      for (auto& t : d.samples) {  // edits show at once; the arms follow at the next iteration
        t.obstacles = editor.obstacles();
        t.target = editor.target();
      }
      d.overlay_final = overlay_final;
      d.animated = animated;
      d.step = step;
      ui::ReacherView::draw(dl, d, cam, panel);
      draw_selection(dl, cam, editor);
    };
    finish_plane_scene(st, s, std::move(draw), cam, 6.0f, st.scene, w, h, key.value(), data);
  }
}

}  // namespace

void register_reacher_live_scene(std::vector<LiveScene>& entries) {
  entries.push_back({"reacher", &AppState::scene, reacher_toolbar, reacher_scene_view});
}

}  // namespace es::studio
