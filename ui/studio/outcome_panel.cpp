#include "ui/studio/outcome_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <chrono>

#include "ui/draw/plot.hpp"
#include "ui/studio/skills_panel.hpp"
#include "ui/studio/snapshot_views.hpp"
#include "ui/studio/tradeoff_panel.hpp"
#include "ui/views/outcome_view.hpp"

namespace es::studio {

namespace {

constexpr int kCells = 80;

// u(o) on a grid over the visible box, normalised to [0, 1] for the colour map.
void draw_utility(ui::DrawList& dl, const FeedbackModel& model, const ui::Camera2D& cam) {
  const OutcomeGrid grid = OutcomeGrid::make(cam.lo(), cam.hi(), kCells);
  const Vec u = model.utility(grid.points);
  const double a = u.minCoeff(), b = u.maxCoeff();
  const double span = b > a ? b - a : 1.0;
  dl.begin_layer(cam.transform(), cam.viewport);
  ui::draw_grid_cells(dl, grid, [&](Eigen::Index k) { return ui::viridis((u[k] - a) / span).with_alpha(200); });
}

struct Others {
  Mat outcomes;
  ui::Color color;
};

void draw_others(ui::DrawList& dl, const std::vector<Others>& others, const ui::Camera2D& cam) {
  dl.begin_layer(cam.transform(), cam.viewport);
  for (const Others& o : others) {
    for (Eigen::Index i = 0; i < o.outcomes.rows(); ++i) {
      dl.point(Eigen::Vector2f(static_cast<float>(o.outcomes(i, 0)), static_cast<float>(o.outcomes(i, 1))), o.color,
               6.0f, ui::colors::kWhite);
    }
  }
}

// The picked skill (skills_panel.hpp): the requested outcome as a ring, the achieved one as a
// dot, joined.
struct PickMarks {
  bool shown = false;
  Eigen::Vector2f requested = Eigen::Vector2f::Zero(), achieved = Eigen::Vector2f::Zero();
};

void draw_pick(ui::DrawList& dl, const PickMarks& m, const ui::Camera2D& cam) {
  if (!m.shown) return;
  dl.begin_layer(cam.transform(), cam.viewport);
  const float px = static_cast<float>(1.0 / cam.pixels_per_unit.x());
  dl.line(m.requested, m.achieved, ui::colors::kBlack, 1.5f);
  dl.circle_outline(m.requested, 7 * px, ui::colors::kBlack, 2.0f);
  dl.point(m.achieved, ui::Color::rgb(0xff7f0e), 9.0f, ui::colors::kBlack);
}

}  // namespace

void draw_outcome_panel(AppState& st) {
  const Snapshot& s = *st.frame_snapshot;
  ImGui::Begin("Outcomes");
  int mode = static_cast<int>(st.settings.heatmap);
  ImGui::RadioButton("density p(o)", &mode, 0);
  ImGui::SameLine();
  ImGui::RadioButton("learned utility", &mode, 1);
  st.remember("heatmap_utility");
  ImGui::SameLine();
  ImGui::RadioButton("none", &mode, 2);
  st.settings.heatmap = static_cast<HeatmapMode>(mode);
  if (st.learners.size() > 1) {
    ImGui::SameLine();
    ImGui::Checkbox("others", &st.settings.show_compare_outcomes);
  }

  ui::OutcomeViewData d = outcome_data(s);
  const bool two_d = !d.finite && d.points.cols() == 2;
  // A sweep point's final samples (the Trade-off tab), beside the live learner's when they are of
  // the same task and outcome space.
  const auto& sweep_point = st.tradeoff.loaded();
  const bool show_sweep_point = sweep_point && two_d && sweep_point->task == s.config.task &&
                                sweep_point->outcome_space == s.outcome && sweep_point->outcomes.cols() == 2;
  if (sweep_point) {
    const ui::Color c = tradeoff_color();
    ImGui::ColorButton("##sweep_point_colour", ImVec4(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f),
                       ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
    ImGui::SameLine();
    if (show_sweep_point) {
      ImGui::Text("sweep: %s (%d samples)", sweep_point->label.c_str(), static_cast<int>(sweep_point->outcomes.rows()));
    } else {
      ImGui::TextDisabled("sweep: %s is of %s, %s: not shown", sweep_point->label.c_str(), sweep_point->task.c_str(),
                          sweep_point->outcome_space.c_str());
    }
    st.remember("sweep_point_legend");
    ImGui::SameLine();
    if (ImGui::SmallButton("clear##sweep_point")) st.tradeoff.clear_loaded();
  }
  const auto& fb = s.feedback;
  const bool utility = st.settings.heatmap == HeatmapMode::kUtility && two_d && fb && !fb->events().empty() &&
                       fb->space_name() == s.outcome;
  if (st.settings.heatmap != HeatmapMode::kDensity) d.update.reset();
  if (utility) d.title = "learned utility: " + s.outcome;

  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const int w = std::max(64, static_cast<int>(avail.x)), h = std::max(64, static_cast<int>(avail.y));
  const ui::Rect panel{0, 0, static_cast<float>(w), static_cast<float>(h)};
  PickMarks pick;
  if (const auto& p = st.skills.picked(); p && two_d && p->result.requested.size() == 2) {
    const Vec& a = p->result.requested;
    const Vec& b = p->result.achieved;
    pick = {true, Eigen::Vector2f(static_cast<float>(a[0]), static_cast<float>(a[1])),
            Eigen::Vector2f(static_cast<float>(b[0]), static_cast<float>(b[1]))};
  }
  const std::uint64_t view = Key()
                                 .add(mode)
                                 .add(st.settings.show_compare_outcomes)
                                 .add(st.learners.size())
                                 .add(pick.shown)
                                 .add(pick.requested)
                                 .add(pick.achieved)
                                 .add(show_sweep_point ? sweep_point->dir.string().size() : 0)
                                 .add(show_sweep_point ? static_cast<const void*>(&*sweep_point) : nullptr)
                                 .value();
  // A click picks the skill of the collected library expected to land there (outcomes as the
  // view shows them: its camera maps pixels back to outcome coordinates).
  const ui::Camera2D click_camera = ui::OutcomeView::default_camera(d, panel);
  Key data;
  data.add(&s).add(fb.get());
  for (int k = 0; k < st.learners.size(); ++k) data.add(st.shown_snapshot(k).get());
  // Finished pictures first; then at most one build in flight.
  if (st.outcomes_job.finish(st.outcomes, *st.debug_draw, st.time)) st.data_redraw_done = true;
  if (!st.outcomes_job.busy() && st.outcomes.due(view, data.value(), w, h, st.time, st.data_redraw_interval())) {
    std::vector<Others> others;
    if (st.settings.show_compare_outcomes && two_d) {
      for (int k = 0; k < st.learners.size(); ++k) {
        const auto o = st.shown_snapshot(k);
        if (k == st.learners.active_index() || !o->last || o->last->outcomes.cols() != 2) continue;
        others.push_back({o->last->outcomes, st.learners.color(k)});
      }
    }
    if (show_sweep_point) others.push_back({sweep_point->outcomes, tradeoff_color()});
    auto build = [d = std::move(d), fb, utility, others = std::move(others), panel, pick] {
      const ui::Camera2D cam = ui::OutcomeView::default_camera(d, panel);
      ui::DrawList dl;
      if (utility) draw_utility(dl, *fb, cam);
      ui::OutcomeView::draw(dl, d, cam, panel);
      draw_others(dl, others, cam);
      draw_pick(dl, pick, cam);
      return dl;
    };
    if (st.pictures) {  // the picture thread builds and draws it
      st.outcomes.render_later(*st.debug_draw, std::move(build), w, h, view, data.value(), st.time);
    } else {
      st.outcomes_job.start(std::move(build), view, data.value(), w, h);
    }
  }
  st.outcomes.image();
  st.remember("outcomes");
  if (two_d && st.outcomes.ready() && ImGui::IsItemHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    const ImVec2 origin = ImGui::GetItemRectMin(), mouse = ImGui::GetIO().MousePos;
    const Vec target = click_camera.to_world(Eigen::Vector2f(mouse.x - origin.x, mouse.y - origin.y));
    request_pick(st, s, target);
  }
  ImGui::End();
}

}  // namespace es::studio
