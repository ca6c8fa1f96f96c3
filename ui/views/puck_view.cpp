#include "ui/views/puck_view.hpp"

#include <algorithm>
#include <cmath>

#include "ui/draw/plot.hpp"

namespace es::ui {
namespace {

const Color kTable = Color::rgb(0xdfe9f3);
const Color kWall = Color::rgb(0x404040);
const Color kGoal = Color::rgb(0x2ca02c);
const Color kPath = Color::rgb(0x1f77b4);
const Color kFinal = Color::rgb(0xe6550d);
const Color kArm = Color::rgb(0x202020);
const Color kPaddle = Color::rgb(0x8c564b);

Eigen::Vector2f v2(const Eigen::Vector2d& p) {
  return p.cast<float>();
}

// Step `step` (-1: the last) of a per-step array, clamped to its last entry.
template <class PerStep>
int clamp_step(const PerStep& path, int step) {
  const int last = static_cast<int>(path.size()) - 1;
  return step < 0 ? last : std::min(step, last);
}

void draw_table(DrawList& dl, const PuckTrace& t) {
  dl.rect_filled(static_cast<float>(t.table_lo.x()), static_cast<float>(t.table_lo.y()),
                 static_cast<float>(t.table_hi.x()), static_cast<float>(t.table_hi.y()), kTable);
  dl.rect_outline(static_cast<float>(t.table_lo.x()), static_cast<float>(t.table_lo.y()),
                  static_cast<float>(t.table_hi.x()), static_cast<float>(t.table_hi.y()), kWall, 3.0f);
  const float x0 = static_cast<float>(t.goal_lo.x()), x1 = static_cast<float>(t.goal_hi.x());
  const float y0 = static_cast<float>(t.goal_lo.y()), y1 = static_cast<float>(t.goal_hi.y());
  dl.rect_filled(x0, y0, x1, y1, kGoal.with_alpha(60));
  dl.rect_outline(x0, y0, x1, y1, kGoal, 2.0f);
  for (int k = 1; k < 3; ++k) {  // the thirds along y
    const float y = y0 + (y1 - y0) * static_cast<float>(k) / 3.0f;
    dl.line(Eigen::Vector2f(x0, y), Eigen::Vector2f(x1, y), kGoal.with_alpha(160), 1.0f);
  }
}

void draw_arm(DrawList& dl, const PuckTrace& t, int step) {
  if (t.joints.empty()) return;
  const int k = clamp_step(t.joints, step);
  const auto& q = t.joints[static_cast<std::size_t>(k)];
  for (std::size_t i = 1; i < q.size(); ++i) dl.line(v2(q[i - 1]), v2(q[i]), kArm, 5.0f);
  for (const auto& j : q) dl.point(v2(j), colors::kWhite, 7.0f, kArm);
  if (!q.empty() && k < static_cast<int>(t.paddle_angle.size())) {
    const double a = t.paddle_angle[static_cast<std::size_t>(k)];
    const Eigen::Vector2f c = v2(q.back());
    const Eigen::Vector2f ex = Eigen::Vector2f(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a))) *
                               static_cast<float>(t.paddle_half_extents.x());
    const Eigen::Vector2f ey = Eigen::Vector2f(static_cast<float>(-std::sin(a)), static_cast<float>(std::cos(a))) *
                               static_cast<float>(t.paddle_half_extents.y());
    dl.quad(c - ex - ey, c + ex - ey, c + ex + ey, c - ex + ey, kPaddle);
  }
}

}  // namespace

Camera2D PuckView::default_camera(const PuckSceneData& data, const Rect& panel) {
  return table_camera(data.samples.empty() ? nullptr : &data.samples.front(), panel);
}

Camera2D PuckView::table_camera(const PuckTrace* t, const Rect& panel) {
  Eigen::Vector2d lo(-0.5, -1.0), hi(3.0, 1.0);
  if (t) {
    lo = t->table_lo.cwiseMin(Eigen::Vector2d::Zero());
    hi = t->table_hi;
  }
  const Eigen::Vector2d margin = 0.05 * (hi - lo);
  return Camera2D::fit(plot_area(panel), lo - margin, hi + margin, true);
}

void PuckView::draw(DrawList& dl, const PuckSceneData& data, const Camera2D& cam, const Rect& panel, const Font& font) {
  dl.begin_overlay(panel);
  draw_grid(dl, cam);
  dl.begin_layer(cam.transform(), cam.viewport);
  if (!data.samples.empty()) draw_table(dl, data.samples.front());
  if (data.show_paths) {
    // Faint paths so that where many samples agree the overlay gets dark.
    const auto alpha = static_cast<std::uint8_t>(std::clamp(900.0 / (data.samples.size() + 8.0), 28.0, 200.0));
    for (const auto& t : data.samples) {
      std::vector<Eigen::Vector2f> path;
      for (const auto& p : t.puck) path.push_back(v2(p));
      if (path.size() > 1) dl.polyline(path, kPath.with_alpha(alpha), 1.5f);
    }
    for (const auto& t : data.samples) {
      if (!t.puck.empty()) dl.point(v2(t.puck.back()), kFinal, 6.5f, Color::rgb(0x7f2704));
    }
  }
  const bool animated = data.animated >= 0 && data.animated < static_cast<int>(data.samples.size());
  if (animated) {
    const PuckTrace& t = data.samples[static_cast<std::size_t>(data.animated)];
    draw_arm(dl, t, data.step);
    if (!t.puck.empty()) {
      const int k = clamp_step(t.puck, data.step);
      std::vector<Eigen::Vector2f> trail;
      for (int i = 0; i <= k; ++i) trail.push_back(v2(t.puck[static_cast<std::size_t>(i)]));
      if (trail.size() > 1) dl.polyline(trail, kArm.with_alpha(200), 2.0f);
      dl.circle_filled(v2(t.puck[static_cast<std::size_t>(k)]), static_cast<float>(t.puck_radius), kArm);
    }
  } else if (!data.samples.empty() && !data.samples.front().puck.empty()) {
    const PuckTrace& t = data.samples.front();  // where the puck starts and the arm rests
    draw_arm(dl, t, 0);
    dl.circle_outline(v2(t.puck.front()), static_cast<float>(t.puck_radius), kArm, 2.0f);
  }
  dl.point(Eigen::Vector2f(0, 0), kArm, 12.0f);  // the arm's base

  dl.begin_overlay(panel);
  draw_axes(dl, font, cam, {"x [m]", "y [m]", data.title});
  std::vector<LegendEntry> legend;
  if (data.show_paths) {
    legend.push_back({LegendEntry::Kind::kLine, "puck paths (" + std::to_string(data.samples.size()) + " samples)",
                      kPath.with_alpha(160)});
    legend.push_back({LegendEntry::Kind::kPoint, "puck at rest (outcome)", kFinal, Color::rgb(0x7f2704)});
  }
  legend.push_back({LegendEntry::Kind::kBox, "goal (thirds)", kGoal.with_alpha(120)});
  if (animated) legend.push_back({LegendEntry::Kind::kLine, "arm, paddle and puck of the replay", kArm});
  draw_legend(dl, font, cam.viewport, legend, 2);
}

}  // namespace es::ui
