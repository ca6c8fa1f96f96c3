#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "ui/studio/app_state.hpp"
#include "ui/studio/scenes/live_scene.hpp"
#include "ui/studio/scenes/scene_overlays.hpp"
#include "ui/studio/skills_panel.hpp"
#include "ui/studio/snapshot_views.hpp"
#include "ui/studio/tradeoff_panel.hpp"
#include "ui/views/table_tennis_view.hpp"
#include "ui/views/table_top_view.hpp"

// Table tennis in the live window: the 3-D scene (orbit, pan, zoom with the mouse), the table
// from above (a click picks a skill whose return lands there) and the rally camera of a match
// played in the Skills tab.
namespace es::studio {

namespace {

// The rally camera: the table from above with the revealed rallies' landing points, and for the
// latest one the opponent's prediction (cross), where it was when the ball landed (its reach as
// a circle, its path from the ready position) and the landing (green: won, red: reached, grey:
// not on the table). The running score is the title.
void draw_rally(ui::DrawList& dl, const RallyResult& r, int revealed, const TableTennisTrace& geometry,
                const OpponentOptions& o, const ui::Rect& panel) {
  ui::TableTennisSceneData d;
  d.counted = "rallies";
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

void table_tennis_toolbar(AppState& st) {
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

void table_tennis_scene_view(AppState& st, const Snapshot& s, int w, int h) {
  ui::TableTennisSceneData d = snapshot_scene<ui::TableTennisSceneData, TableTennisTrace>(s);
  const auto& picked = st.skills.picked();
  const auto* picked_trace = picked ? trace_as<TableTennisTrace>(picked->rollout) : nullptr;
  if (picked_trace) d.samples.push_back(*picked_trace);
  const int sel = replayed_sample(st, static_cast<int>(d.samples.size()), picked_trace != nullptr);
  const TableTennisTrace* replayed = sel >= 0 ? &d.samples[static_cast<std::size_t>(sel)] : nullptr;
  const int step = replayed ? replay_step(st, static_cast<int>(replayed->ball_path.size()), replayed->dt) : -1;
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
        dl.point(Eigen::Vector3f(static_cast<float>(b[0]), static_cast<float>(b[1]), static_cast<float>(z)),
                 kSelectionColor, 10.0f, ui::colors::kBlack);
      }
    }
    st.scene_3d.render(*st.debug_draw, dl, w, h, key.value(), data, st.time);
    st.data_redraw_done |= st.scene_3d.last_redraw_was_data();
    st.scene_3d.set_cost(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
}

}  // namespace

void register_table_tennis_live_scene(std::vector<LiveScene>& entries) {
  entries.push_back({"table-tennis", &AppState::scene_3d, table_tennis_toolbar, table_tennis_scene_view});
}

}  // namespace es::studio
