#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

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

// What the 3-D scene, the table top and the rally camera are drawn from: copies of the window's
// state and the (immutable) snapshot, so that the picture thread can build them.
struct TableTennisPicture {
  std::shared_ptr<const Snapshot> snapshot;
  std::optional<TableTennisTrace> picked;
  std::optional<PickedSkill> pick_marks;  // a picked skill whose outcome is a point on the table
  std::optional<Mat> sweep_outcomes;
  std::optional<RallyResult> rally;
  int revealed = 0;
  OpponentOptions opponent;
  bool show_paths = true, top = false;
  int animated = -1, step = -1;
  ui::OrbitCamera orbit;
  ui::Rect panel;

  ui::DrawList draw() const {
    ui::TableTennisSceneData d = snapshot_scene<ui::TableTennisSceneData, TableTennisTrace>(*snapshot);
    if (picked) d.samples.push_back(*picked);
    d.show_paths = show_paths;
    d.animated = animated;
    d.step = step;
    ui::DrawList dl;
    if (rally) {
      const TableTennisTrace geometry = d.samples.empty() ? TableTennisTrace{} : d.samples.front();
      draw_rally(dl, *rally, revealed, geometry, opponent, panel);
    } else if (top) {
      const ui::Camera2D cam = ui::TableTopView::default_camera(d, panel);
      ui::TableTopView::draw(dl, d, cam, panel);
      if (pick_marks) {
        dl.begin_layer(cam.transform(), cam.viewport);
        draw_pick_marks(dl, *pick_marks, static_cast<float>(1.0 / cam.pixels_per_unit.x()));
      }
      if (sweep_outcomes) {
        dl.begin_layer(cam.transform(), cam.viewport);
        draw_sweep_points(dl, *sweep_outcomes, 7.0f);
      }
    } else {
      ui::TableTennisView::draw(dl, d, orbit, panel);
      const float z = static_cast<float>(d.samples.empty() ? 0.76 : d.samples.front().table_height + 0.002);
      if (sweep_outcomes) {  // on the table top, seen in 3-D
        dl.begin_layer(orbit.transform(), orbit.viewport);
        const Mat& o = *sweep_outcomes;
        for (Eigen::Index i = 0; i < o.rows(); ++i) {
          dl.point(Eigen::Vector3f(static_cast<float>(o(i, 0)), static_cast<float>(o(i, 1)), z), tradeoff_color(), 7.0f,
                   ui::colors::kWhite);
        }
      }
      if (pick_marks) {  // on the table top, seen in 3-D
        dl.begin_layer(orbit.transform(), orbit.viewport);
        const Vec& a = pick_marks->result.requested;
        const Vec& b = pick_marks->result.achieved;
        dl.point(Eigen::Vector3f(static_cast<float>(a[0]), static_cast<float>(a[1]), z), ui::colors::kWhite, 12.0f,
                 ui::colors::kBlack);
        dl.point(Eigen::Vector3f(static_cast<float>(b[0]), static_cast<float>(b[1]), z), kSelectionColor, 10.0f,
                 ui::colors::kBlack);
      }
    }
    return dl;
  }
};

void table_tennis_scene_view(AppState& st, const Snapshot& s, int w, int h) {
  // The traces are read in place here; the picture copies them on the picture thread.
  std::vector<const TableTennisTrace*> traces = snapshot_trace_pointers<TableTennisTrace>(s);
  const auto& picked = st.skills.picked();
  const auto* picked_trace = picked ? trace_as<TableTennisTrace>(picked->rollout) : nullptr;
  if (picked_trace) traces.push_back(picked_trace);
  const int sel = replayed_sample(st, static_cast<int>(traces.size()), picked_trace != nullptr);
  const TableTennisTrace* replayed = sel >= 0 ? traces[static_cast<std::size_t>(sel)] : nullptr;
  const int step = replayed ? replay_step(st, static_cast<int>(replayed->ball_path.size()), replayed->dt) : -1;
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
    ui::TableTennisSceneData geometry;
    if (!traces.empty()) geometry.samples.push_back(*traces.front());
    const ImVec2 origin = ImGui::GetItemRectMin(), mouse = ImGui::GetIO().MousePos;
    const Eigen::Vector2d at = ui::TableTopView::default_camera(geometry, panel)
                                   .to_world(Eigen::Vector2f(mouse.x - origin.x, mouse.y - origin.y));
    request_pick(st, s, at);
  }
  if (!top && !rally && ImGui::IsItemHovered()) {
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) st.orbit.orbit(-io.MouseDelta.x * 0.01, io.MouseDelta.y * 0.01);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right)) st.orbit.pan_pixels({io.MouseDelta.x, io.MouseDelta.y});
    if (io.MouseWheel != 0) st.orbit.zoom(std::pow(0.9, io.MouseWheel));
  }
  const bool show_paths = st.settings.overlay_samples;
  Key key;
  key.add(w).add(h).add(show_paths).add(sel).add(top).add(rally).add(picked_trace).add(st.skills.revealed());
  key.add(st.skills.rally() ? &*st.skills.rally() : nullptr);
  // A sweep point's final landing points (the Trade-off tab), purple as in the Outcomes view.
  const LoadedPoint* sweep_point = sweep_points_in_plane(st, s);
  key.add(static_cast<const void*>(sweep_point));
  key.add(st.orbit.yaw).add(st.orbit.pitch).add(st.orbit.distance).add(st.orbit.target);
  // The 3-D scene is costly under llvmpipe: its replay advances at the live redraw rate.
  const std::uint64_t data = Key().add(&s).add(step).value();
  if (!st.scene_3d.due(key.value(), data, w, h, st.time, st.live_redraw_interval)) return;
  TableTennisPicture p;
  p.snapshot = st.frame_snapshot;
  if (p.snapshot.get() != &s) p.snapshot = std::make_shared<const Snapshot>(s);  // not the frame's: a copy
  if (picked_trace) p.picked = *picked_trace;
  if (pick_in_plane(st, s)) p.pick_marks = *picked;
  if (sweep_point) p.sweep_outcomes = sweep_point->outcomes;
  if (rally && st.skills.rally()) {
    p.rally = *st.skills.rally();
    p.revealed = st.skills.revealed();
    p.opponent = st.skills.rally_settings().opponent;
  }
  p.show_paths = show_paths;
  p.top = top || rally;
  p.animated = sel;
  p.step = step;
  p.orbit = st.orbit;
  p.panel = panel;
  st.scene_3d.render_later(
      *st.debug_draw, [p = std::move(p)] { return p.draw(); }, w, h, key.value(), data, st.time);
}

}  // namespace

void register_table_tennis_live_scene(std::vector<LiveScene>& entries) {
  entries.push_back({"table-tennis", &AppState::scene_3d, table_tennis_toolbar, table_tennis_scene_view});
}

}  // namespace es::studio
