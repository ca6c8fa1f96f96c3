#include "ui/views/table_top_view.hpp"

#include <cstdio>

#include "ui/draw/plot.hpp"

namespace es::ui {
namespace {
const Color kTable = Color::rgb(0x1d4f91);
const Color kLine = Color::rgb(0xf4f4f4);
const Color kTarget = Color::rgb(0xd62728);

TableTennisTrace geometry(const TableTennisSceneData& d) {
  return d.samples.empty() ? TableTennisTrace{} : d.samples[0];
}
}  // namespace

Camera2D TableTopView::default_camera(const TableTennisSceneData& d, const Rect& panel) {
  const TableTennisTrace g = geometry(d);
  const Eigen::Vector2d half(g.table_length / 2 + 0.35, g.table_width / 2 + 0.3);
  return Camera2D::fit(plot_area(panel), -half, half, true);
}

void TableTopView::draw(DrawList& dl, const TableTennisSceneData& d, const Camera2D& cam, const Rect& panel,
                        const Font& font) {
  const TableTennisTrace g = geometry(d);
  const float L = static_cast<float>(g.table_length / 2), W = static_cast<float>(g.table_width / 2);
  dl.begin_overlay(panel);
  draw_grid(dl, cam);
  dl.begin_layer(cam.transform(), cam.viewport);
  const float px = static_cast<float>(1.0 / cam.pixels_per_unit.x());
  dl.rect_filled(-L, -W, L, W, kTable);
  const float lw = 0.02f;  // the table's 2 cm white lines, as filled strips
  dl.rect_filled(-L, -W, L, -W + lw, kLine);
  dl.rect_filled(-L, W - lw, L, W, kLine);
  dl.rect_filled(-L, -W, -L + lw, W, kLine);
  dl.rect_filled(L - lw, -W, L, W, kLine);
  dl.rect_filled(-L, -0.0015f, L, 0.0015f, kLine);
  dl.line(Eigen::Vector2f(0, -W - 0.15f), Eigen::Vector2f(0, W + 0.15f), Color::rgb(0x202020), 4.0f);  // net
  int landed = 0, on_side = 0;
  for (const auto& t : d.samples) {
    if (!t.landed) continue;
    ++landed;
    on_side += t.landing_point.x() < 0 ? 1 : 0;
    const Color c = t.landing_point.x() < 0 ? colors::kWhite : Color::rgb(0xff9896);
    dl.point(Eigen::Vector2f(static_cast<float>(t.landing_point.x()), static_cast<float>(t.landing_point.y())), c, 9.0f,
             colors::kBlack);
  }
  if (!d.samples.empty()) {
    const Eigen::Vector2f tg(static_cast<float>(d.samples[0].target.x()), static_cast<float>(d.samples[0].target.y()));
    const float s = 9 * px;
    dl.line(Eigen::Vector2f(tg.x() - s, tg.y() - s), Eigen::Vector2f(tg.x() + s, tg.y() + s), kTarget, 3.0f);
    dl.line(Eigen::Vector2f(tg.x() - s, tg.y() + s), Eigen::Vector2f(tg.x() + s, tg.y() - s), kTarget, 3.0f);
  }
  dl.begin_overlay(panel);
  draw_axes(dl, font, cam, {"x [m]  (opponent \u2190   net   \u2192 robot)", "y [m]", d.title});
  char buf[96];
  std::snprintf(buf, sizeof buf, "landing points (%d of %d %s; %d on the opponent half)", landed,
                static_cast<int>(d.samples.size()), d.counted.c_str(), on_side);
  draw_legend(
      dl, font, cam.viewport,
      {{LegendEntry::Kind::kPoint, buf, colors::kWhite, colors::kBlack}, {LegendEntry::Kind::kLine, "target", kTarget}},
      1);
}

}  // namespace es::ui
