#include "ui/studio/scene_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "ui/studio/skills_panel.hpp"
#include "ui/studio/snapshot_views.hpp"
#include "ui/studio/tradeoff_panel.hpp"
#include "ui/views/reacher_view.hpp"
#include "ui/views/table_tennis_view.hpp"
#include "ui/views/table_top_view.hpp"

namespace es::studio {

namespace {

constexpr ui::Color kSelection = ui::Color::rgb(0xff7f0e);

// The picked skill's requested outcome (ring) and achieved one (dot) where they are points of
// the scene's plane: 2-D outcomes in metres (the reacher's joint positions, the table tennis
// landing point on the table top).
bool pick_in_plane(const AppState& st, const Snapshot& s) {
  const auto& p = st.skills.picked();
  return p && p->result.requested.size() == 2 && s.space.dim == 2 && s.space.unit == "m";
}

void draw_pick_marks(ui::DrawList& dl, const PickedSkill& p, float px) {
  const Eigen::Vector2f a(static_cast<float>(p.result.requested[0]), static_cast<float>(p.result.requested[1]));
  const Eigen::Vector2f b(static_cast<float>(p.result.achieved[0]), static_cast<float>(p.result.achieved[1]));
  dl.circle_outline(a, 8 * px, ui::colors::kBlack, 2.5f);
  dl.point(b, kSelection, 10.0f, ui::colors::kBlack);
}

// The rally camera: the table from above with the revealed rallies' landing points, and for the
// latest one the opponent's prediction (cross), where it was when the ball landed (its reach as
// a circle, its path from the ready position) and the landing (green: won, red: reached, grey:
// not on the table). The running score is the title.
void draw_rally(ui::DrawList& dl, const RallyResult& r, int revealed, const TableTennisTrace& geometry,
                const OpponentOptions& o, const ui::Rect& panel) {
  ui::TableTennisSceneData d;
  const int n = std::clamp(revealed, 0, static_cast<int>(r.log.size()));
  int won = 0, on_table = 0;
  for (int i = 0; i < n; ++i) {
    const RallyRecord& x = r.log[static_cast<std::size_t>(i)];
    TableTennisTrace t = geometry;
    t.ball_path.clear();
    t.link_segments.clear();
    t.racket_poses.clear();
    t.landed = x.ball.landed;
    t.landing_point = Eigen::Vector3d(x.ball.landing.x(), x.ball.landing.y(), geometry.table_height);
    d.samples.push_back(std::move(t));
    won += x.won;
    on_table += x.ball.on_table;
  }
  if (d.samples.empty()) d.samples.push_back(geometry);
  char title[128];
  std::snprintf(title, sizeof title, "rally %d of %d: won %d, on the table %d", n, static_cast<int>(r.log.size()), won,
                on_table);
  d.title = title;
  const ui::Camera2D cam = ui::TableTopView::default_camera(d, panel);
  ui::TableTopView::draw(dl, d, cam, panel);
  if (n == 0) return;
  dl.begin_layer(cam.transform(), cam.viewport);
  const float px = static_cast<float>(1.0 / cam.pixels_per_unit.x());
  for (int i = 0; i < n; ++i) {  // reached returns ringed in red
    const RallyRecord& x = r.log[static_cast<std::size_t>(i)];
    if (x.reached)
      dl.circle_outline(Eigen::Vector2f(x.ball.landing.cast<float>()), 6 * px, ui::Color::rgb(0xd62728), 1.5f);
  }
  const RallyRecord& last = r.log[static_cast<std::size_t>(n - 1)];
  const Eigen::Vector2f ready = o.ready.cast<float>(), at = last.opponent_at.cast<float>();
  const Eigen::Vector2f p = last.prediction.cast<float>();
  const ui::Color opponent = ui::Color::rgb(0xff7f0e);
  dl.line(ready, at, opponent, 2.0f);
  dl.circle_outline(at, static_cast<float>(o.reach), opponent, 2.5f);
  const float s = 8 * px;
  dl.line(Eigen::Vector2f(p - Eigen::Vector2f(s, s)), Eigen::Vector2f(p + Eigen::Vector2f(s, s)), ui::colors::kBlack,
          2.5f);
  dl.line(Eigen::Vector2f(p - Eigen::Vector2f(s, -s)), Eigen::Vector2f(p + Eigen::Vector2f(s, -s)), ui::colors::kBlack,
          2.5f);
  const ui::Color c = last.won       ? ui::Color::rgb(0x2ca02c)
                      : last.reached ? ui::Color::rgb(0xd62728)
                                     : ui::Color::rgb(0x888888);
  dl.point(Eigen::Vector2f(last.ball.landing.cast<float>()), c, 14.0f, ui::colors::kBlack);
}

// The Trade-off tab's loaded sweep point, when it is of this task and outcome space and its
// outcomes are points of the scene's plane; null otherwise.
const LoadedPoint* sweep_points_in_plane(const AppState& st, const Snapshot& s) {
  const auto& p = st.tradeoff.loaded();
  const bool in_plane =
      p && p->task == s.config.task && p->outcome_space == s.outcome && scene_outcomes(s) && p->outcomes.cols() == 2;
  return in_plane ? &*p : nullptr;
}

// Its outcomes as purple dots, as in the Outcomes view (into the current 2-D layer).
void draw_sweep_points(ui::DrawList& dl, const Mat& o, float size) {
  for (Eigen::Index i = 0; i < o.rows(); ++i) {
    dl.point(Eigen::Vector2f(static_cast<float>(o(i, 0)), static_cast<float>(o(i, 1))), tradeoff_color(), size,
             ui::colors::kWhite);
  }
}

void reacher_toolbar(AppState& st) {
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
ui::Camera2D reacher_camera(const ui::ReacherSceneData& d, const ui::Rect& panel) {
  ui::ReacherSceneData fit;
  if (!d.samples.empty()) {
    fit.samples.push_back(d.samples[0]);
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
    dl.circle_outline(c, static_cast<float>(o.radius) + 4 * px, kSelection, 2.5f);
  } else {
    const float r = static_cast<float>(o.half_extents.norm()) + 4 * px;
    dl.circle_outline(c, r, kSelection, 2.0f);
  }
}

void reacher_scene_view(AppState& st, const Snapshot& s, int w, int h) {
  st.editor.sync(s.task ? s.task->options() : nlohmann::json());
  ui::ReacherSceneData d = reacher_scene(s);
  for (auto& t : d.samples) {  // edits show at once; the arms follow at the next iteration
    t.obstacles = st.editor.obstacles();
    t.target = st.editor.target();
  }
  // A picked skill replays in place of the selected sample.
  const auto& picked = st.skills.picked();
  const auto* picked_trace = picked ? std::get_if<ReacherTrace>(&picked->rollout.trace) : nullptr;
  if (picked_trace) {
    d.samples.push_back(*picked_trace);
    d.samples.back().obstacles = st.editor.obstacles();
    d.samples.back().target = st.editor.target();
  }
  const int n = static_cast<int>(d.samples.size());
  const int sel = picked_trace ? n - 1 : n ? std::clamp(st.selected_sample, 0, n - 1) : -1;
  int step = -1;
  if (sel >= 0 && st.settings.replay) {
    const auto& t = d.samples[static_cast<std::size_t>(sel)];
    const int steps = static_cast<int>(t.joints.size());
    step = std::min(steps - 1, static_cast<int>(st.replay_time / std::max(1e-3, t.dt)));
    if (st.replay_time > steps * t.dt + 0.6) st.replay_time = 0;  // loop with a short rest
  }
  d.overlay_final = st.settings.overlay_samples;
  d.animated = st.settings.replay || !st.settings.overlay_samples ? sel : -1;
  d.step = step;

  const ui::Rect panel{0, 0, static_cast<float>(w), static_cast<float>(h)};
  const ui::Camera2D cam = reacher_camera(d, panel);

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
  key.add(w).add(h).add(d.overlay_final).add(d.animated).add(d.step).add(st.editor.selected());
  key.add(st.editor.target()).add(picked_trace);
  // A sweep point's final outcomes (the Trade-off tab), where they are points of the scene's plane.
  const LoadedPoint* sweep_point = sweep_points_in_plane(st, s);
  key.add(static_cast<const void*>(sweep_point));
  for (const auto& o : st.editor.obstacles()) key.add(o.center);
  const std::uint64_t data = Key().add(&s).value();
  if (st.scene.due(key.value(), data, w, h, st.time, st.live_redraw_interval, !st.data_redraw_done)) {
    const auto t0 = std::chrono::steady_clock::now();
    ui::DrawList dl;
    ui::ReacherView::draw(dl, d, cam, panel);
    draw_selection(dl, cam, st.editor);
    if (pick_in_plane(st, s)) {
      dl.begin_layer(cam.transform(), cam.viewport);
      draw_pick_marks(dl, *picked, static_cast<float>(1.0 / cam.pixels_per_unit.x()));
    }
    if (sweep_point) {
      dl.begin_layer(cam.transform(), cam.viewport);
      draw_sweep_points(dl, sweep_point->outcomes, 6.0f);
    }
    st.scene.render(*st.debug_draw, dl, w, h, key.value(), data, st.time);
    st.scene.set_cost(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    st.data_redraw_done |= st.scene.last_redraw_was_data();
  }
}

void table_tennis_scene_view(AppState& st, const Snapshot& s, int w, int h) {
  ui::TableTennisSceneData d = table_tennis_scene(s);
  const auto& picked = st.skills.picked();
  const auto* picked_trace = picked ? std::get_if<TableTennisTrace>(&picked->rollout.trace) : nullptr;
  if (picked_trace) d.samples.push_back(*picked_trace);
  const int n = static_cast<int>(d.samples.size());
  const int sel = picked_trace ? n - 1 : n ? std::clamp(st.selected_sample, 0, n - 1) : -1;
  int step = -1;
  if (sel >= 0 && st.settings.replay) {
    const auto& t = d.samples[static_cast<std::size_t>(sel)];
    const int steps = static_cast<int>(t.ball_path.size());
    step = std::min(steps - 1, static_cast<int>(st.replay_time / std::max(1e-3, t.dt)));
    if (st.replay_time > steps * t.dt + 0.6) st.replay_time = 0;
  }
  d.show_paths = st.settings.overlay_samples;
  d.animated = sel;
  d.step = step;
  const ui::Rect panel{0, 0, static_cast<float>(w), static_cast<float>(h)};
  const bool top = st.settings.tt_camera == TableTennisCamera::kTop;
  const bool rally = st.settings.tt_camera == TableTennisCamera::kRally;
  if (!st.orbit_initialised) {
    st.orbit = ui::TableTennisView::default_camera(panel);
    st.orbit_initialised = true;
  }
  st.orbit.viewport = ui::TableTennisView::default_camera(panel).viewport;
  if (top && ImGui::IsItemHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && scene_outcomes(s)) {
    // A click on the table top asks for a skill whose return lands there.
    const ImVec2 origin = ImGui::GetItemRectMin(), mouse = ImGui::GetIO().MousePos;
    const Eigen::Vector2d at =
        ui::TableTopView::default_camera(d, panel).to_world(Eigen::Vector2f(mouse.x - origin.x, mouse.y - origin.y));
    request_pick(st, s, at);
  }
  if (!top && !rally && ImGui::IsItemHovered()) {
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) st.orbit.orbit(-io.MouseDelta.x * 0.01, io.MouseDelta.y * 0.01);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right)) st.orbit.pan_pixels({io.MouseDelta.x, io.MouseDelta.y});
    if (io.MouseWheel != 0) st.orbit.zoom(std::pow(0.9, io.MouseWheel));
  }
  Key key;
  key.add(w).add(h).add(d.show_paths).add(d.animated).add(top).add(rally).add(picked_trace).add(st.skills.revealed());
  key.add(st.skills.rally() ? &*st.skills.rally() : nullptr);
  // A sweep point's final landing points (the Trade-off tab), purple as in the Outcomes view.
  const LoadedPoint* sweep_point = sweep_points_in_plane(st, s);
  key.add(static_cast<const void*>(sweep_point));
  key.add(st.orbit.yaw).add(st.orbit.pitch).add(st.orbit.distance).add(st.orbit.target);
  // The 3-D scene is costly under llvmpipe: its replay advances at the live redraw rate.
  const std::uint64_t data = Key().add(&s).add(d.step).value();
  if (st.scene_3d.due(key.value(), data, w, h, st.time, st.live_redraw_interval, !st.data_redraw_done)) {
    const auto t0 = std::chrono::steady_clock::now();
    ui::DrawList dl;
    const bool marks = pick_in_plane(st, s);
    if (rally && st.skills.rally()) {
      const TableTennisTrace geometry = d.samples.empty() ? TableTennisTrace{} : d.samples.front();
      draw_rally(dl, *st.skills.rally(), st.skills.revealed(), geometry, st.skills.rally_settings().opponent, panel);
    } else if (top || rally) {
      const ui::Camera2D cam = ui::TableTopView::default_camera(d, panel);
      ui::TableTopView::draw(dl, d, cam, panel);
      if (marks) {
        dl.begin_layer(cam.transform(), cam.viewport);
        draw_pick_marks(dl, *picked, static_cast<float>(1.0 / cam.pixels_per_unit.x()));
      }
      if (sweep_point) {
        dl.begin_layer(cam.transform(), cam.viewport);
        draw_sweep_points(dl, sweep_point->outcomes, 7.0f);
      }
    } else {
      ui::TableTennisView::draw(dl, d, st.orbit, panel);
      if (sweep_point) {  // on the table top, seen in 3-D
        dl.begin_layer(st.orbit.transform(), st.orbit.viewport);
        const float z = static_cast<float>(d.samples.empty() ? 0.76 : d.samples.front().table_height + 0.002);
        const Mat& o = sweep_point->outcomes;
        for (Eigen::Index i = 0; i < o.rows(); ++i) {
          dl.point(Eigen::Vector3f(static_cast<float>(o(i, 0)), static_cast<float>(o(i, 1)), z), tradeoff_color(), 7.0f,
                   ui::colors::kWhite);
        }
      }
      if (marks) {  // on the table top, seen in 3-D
        dl.begin_layer(st.orbit.transform(), st.orbit.viewport);
        const double z = d.samples.empty() ? 0.76 : d.samples.front().table_height + 0.002;
        const Vec& a = picked->result.requested;
        const Vec& b = picked->result.achieved;
        dl.point(Eigen::Vector3f(static_cast<float>(a[0]), static_cast<float>(a[1]), static_cast<float>(z)),
                 ui::colors::kWhite, 12.0f, ui::colors::kBlack);
        dl.point(Eigen::Vector3f(static_cast<float>(b[0]), static_cast<float>(b[1]), static_cast<float>(z)), kSelection,
                 10.0f, ui::colors::kBlack);
      }
    }
    st.scene_3d.render(*st.debug_draw, dl, w, h, key.value(), data, st.time);
    st.data_redraw_done |= st.scene_3d.last_redraw_was_data();
    st.scene_3d.set_cost(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
}

}  // namespace

void draw_scene_panel(AppState& st) {
  const Snapshot& s = *st.frame_snapshot;
  ImGui::Begin("Scene");
  const bool reacher = s.config.task == "reacher";
  ImGui::Checkbox("all samples", &st.settings.overlay_samples);
  st.remember("overlay");
  ImGui::SameLine();
  ImGui::Checkbox("replay selected", &st.settings.replay);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70);
  ImGui::SliderFloat("speed", &st.settings.replay_speed, 0.1f, 3.0f, "%.1fx");
  ImGui::SameLine();
  if (reacher) {
    ImGui::NewLine();  // the editing tools get their own row at 1280 x 720
    ImGui::TextDisabled("edit:");
    ImGui::SameLine();
    reacher_toolbar(st);
  } else {
    int cam = static_cast<int>(st.settings.tt_camera);
    ImGui::RadioButton("3-D", &cam, 0);
    ImGui::SameLine();
    ImGui::RadioButton("top", &cam, 1);
    ImGui::SameLine();
    ImGui::BeginDisabled(!st.skills.rally());
    ImGui::RadioButton("rally", &cam, 2);
    ImGui::EndDisabled();
    st.remember("camera_rally");
    st.settings.tt_camera = static_cast<TableTennisCamera>(cam);
  }
  st.replay_time += ImGui::GetIO().DeltaTime * st.settings.replay_speed;

  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const int w = std::max(64, static_cast<int>(avail.x)), h = std::max(64, static_cast<int>(avail.y));
  // The image goes first (last frame's picture, same size unless resized) so that its rectangle
  // is known for mouse handling; the picture is redrawn below if anything changed.
  ViewCanvas& canvas = reacher ? st.scene : st.scene_3d;
  if (canvas.ready() && canvas.width() == w && canvas.height() == h) {
    canvas.image();
  } else {
    ImGui::Dummy(ImVec2(static_cast<float>(w), static_cast<float>(h)));
  }
  st.remember("scene");
  if (reacher) {
    reacher_scene_view(st, s, w, h);
  } else {
    table_tennis_scene_view(st, s, w, h);
  }
  ImGui::End();
}

}  // namespace es::studio
