#include "ui/studio/scenes/scene_overlays.hpp"

#include <algorithm>
#include <optional>

#include "ui/studio/skills_panel.hpp"
#include "ui/studio/tradeoff_panel.hpp"

namespace es::studio {

int replayed_sample(const AppState& st, int n, bool picked) {
  return picked ? n - 1 : n ? std::clamp(st.selected_sample, 0, n - 1) : -1;
}

int replay_step(AppState& st, int steps, double dt) {
  if (!st.settings.replay || steps <= 0) return -1;
  const int step = std::min(steps - 1, static_cast<int>(st.replay_time / std::max(1e-3, dt)));
  if (st.replay_time > steps * dt + 0.6) st.replay_time = 0;
  return step;
}

bool pick_in_plane(const AppState& st, const Snapshot& s) {
  const auto& p = st.skills.picked();
  return p && p->result.requested.size() == 2 && s.space.dim == 2 && s.space.unit == "m";
}

void draw_pick_marks(ui::DrawList& dl, const PickedSkill& p, float px) {
  const Eigen::Vector2f a(static_cast<float>(p.result.requested[0]), static_cast<float>(p.result.requested[1]));
  const Eigen::Vector2f b(static_cast<float>(p.result.achieved[0]), static_cast<float>(p.result.achieved[1]));
  dl.circle_outline(a, 8 * px, ui::colors::kBlack, 2.5f);
  dl.point(b, kSelectionColor, 10.0f, ui::colors::kBlack);
}

const LoadedPoint* sweep_points_in_plane(const AppState& st, const Snapshot& s) {
  const auto& p = st.tradeoff.loaded();
  const bool in_plane =
      p && p->task == s.config.task && p->outcome_space == s.outcome && scene_outcomes(s) && p->outcomes.cols() == 2;
  return in_plane ? &*p : nullptr;
}

void draw_sweep_points(ui::DrawList& dl, const Mat& o, float size) {
  for (Eigen::Index i = 0; i < o.rows(); ++i) {
    dl.point(Eigen::Vector2f(static_cast<float>(o(i, 0)), static_cast<float>(o(i, 1))), tradeoff_color(), size,
             ui::colors::kWhite);
  }
}

void finish_plane_scene(AppState& st, const Snapshot& s, std::function<void(ui::DrawList&)> draw_task,
                        const ui::Camera2D& cam, float sweep_dot, ViewCanvas& canvas, int width, int height,
                        std::uint64_t key, std::uint64_t data) {
  std::optional<PickedSkill> marks;
  if (pick_in_plane(st, s)) marks = *st.skills.picked();
  std::optional<Mat> sweep;
  if (const LoadedPoint* sweep_point = sweep_points_in_plane(st, s)) sweep = sweep_point->outcomes;
  canvas.render_later(
      *st.debug_draw,
      [draw_task = std::move(draw_task), marks = std::move(marks), sweep = std::move(sweep), cam, sweep_dot] {
        ui::DrawList dl;
        draw_task(dl);
        if (marks) {
          dl.begin_layer(cam.transform(), cam.viewport);
          draw_pick_marks(dl, *marks, static_cast<float>(1.0 / cam.pixels_per_unit.x()));
        }
        if (sweep) {
          dl.begin_layer(cam.transform(), cam.viewport);
          draw_sweep_points(dl, *sweep, sweep_dot);
        }
        return dl;
      },
      width, height, key, data, st.time);
}

std::shared_ptr<const Snapshot> shared_snapshot(const AppState& st, const Snapshot& s) {
  return st.frame_snapshot.get() == &s ? st.frame_snapshot : std::make_shared<const Snapshot>(s);
}

}  // namespace es::studio
