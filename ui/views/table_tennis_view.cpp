#include "ui/views/table_tennis_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ui/draw/mesh_builder.hpp"
#include "ui/draw/plot.hpp"

namespace es::ui {
namespace {

const Color kTable = Color::rgb(0x1d4f91);
const Color kLine = Color::rgb(0xf4f4f4);
const Color kFloor = Color::rgb(0xd9d4cc);
const Color kIncoming = Color::rgb(0x7f7f7f);
const Color kBall = Color::rgb(0xff8c1a);
const Color kRobot = Color::rgb(0xb8b8c0);
const Color kTarget = Color::rgb(0xd62728);

Eigen::Vector3f f(const Eigen::Vector3d& v) {
  return v.cast<float>();
}

// Table geometry from any sample (the trace carries it), else the ITTF sizes.
TableTennisTrace geometry(const TableTennisSceneData& d) {
  return d.samples.empty() ? TableTennisTrace{} : d.samples[0];
}

void add_table(DrawList& dl, const TableTennisTrace& g) {
  const double L = g.table_length, W = g.table_width, H = g.table_height, T = 0.03;
  add_box(dl, {0, 0, H - T / 2}, {L / 2, W / 2, T / 2}, kTable);
  const double lw = 0.02, z = H + 0.0015;
  add_box(dl, {L / 2 - lw / 2, 0, z}, {lw / 2, W / 2, 0.001}, kLine);  // end lines
  add_box(dl, {-L / 2 + lw / 2, 0, z}, {lw / 2, W / 2, 0.001}, kLine);
  add_box(dl, {0, W / 2 - lw / 2, z}, {L / 2, lw / 2, 0.001}, kLine);  // side lines
  add_box(dl, {0, -W / 2 + lw / 2, z}, {L / 2, lw / 2, 0.001}, kLine);
  add_box(dl, {0, 0, z}, {L / 2, 0.003 / 2 + 0.0015, 0.001}, kLine);  // centre line
  for (int sx = -1; sx <= 1; sx += 2) {
    for (int sy = -1; sy <= 1; sy += 2) {
      add_box(dl, {sx * (L / 2 - 0.2), sy * (W / 2 - 0.15), (H - T) / 2}, {0.03, 0.03, (H - T) / 2},
              Color::rgb(0x3a3a3a));
    }
  }
  const double overhang = 0.1525;
  add_box(dl, {0, 0, H + g.net_height / 2}, {0.004, W / 2 + overhang, g.net_height / 2}, Color::rgb(0x2b2b2b, 150));
  add_box(dl, {0, 0, H + g.net_height - 0.006}, {0.005, W / 2 + overhang, 0.006}, kLine);
}

void add_floor_grid(DrawList& dl) {
  for (int i = -8; i <= 8; ++i) {
    const float v = 0.5f * static_cast<float>(i);
    dl.line(Eigen::Vector3f(v, -3.0f, 0.001f), Eigen::Vector3f(v, 3.0f, 0.001f), Color::rgb(0xbdb7ad), 1.0f);
    if (std::abs(v) <= 3.0f) {
      dl.line(Eigen::Vector3f(-4.0f, v, 0.001f), Eigen::Vector3f(4.0f, v, 0.001f), Color::rgb(0xbdb7ad), 1.0f);
    }
  }
}

int shown_step(const TableTennisTrace& t, int step) {
  const int n = static_cast<int>(t.ball_path.size());
  if (n == 0) return -1;
  if (step >= 0) return std::min(step, n - 1);
  if (t.hit) return std::clamp(static_cast<int>(std::lround(t.hit_time / t.dt)), 0, n - 1);
  return n - 1;
}

}  // namespace

Color returned_path_color(const TableTennisTrace& t) {
  if (!t.hit) return Color::rgb(0x9e9e9e);
  if (t.landed && t.landing_point.x() < 0) return Color::rgb(0x1f77b4);
  return Color::rgb(0xd62728);
}

OrbitCamera TableTennisView::default_camera(const Rect& panel) {
  OrbitCamera c;
  c.viewport =
      plot_area(panel, PlotStyle{.margin_left = 10, .margin_right = 10, .margin_top = 44, .margin_bottom = 10});
  c.target = Eigen::Vector3d(0.35, 0.0, 0.85);
  c.yaw = 1.25;  // from the -y side, a little behind the opponent
  c.pitch = 0.42;
  c.distance = 5.0;
  c.fov_y = 0.62;
  return c;
}

void TableTennisView::draw(DrawList& dl, const TableTennisSceneData& d, const OrbitCamera& cam, const Rect& panel,
                           const Font& font) {
  const TableTennisTrace g = geometry(d);
  Layer& world = dl.begin_layer(cam.transform(), cam.viewport, true);
  world.lit = true;
  world.eye = f(cam.eye());
  world.light_dir = Eigen::Vector3f(0.35f, -0.55f, 1.0f);
  dl.rect_filled(-4.0f, -3.0f, 4.0f, 3.0f, kFloor);
  add_floor_grid(dl);
  add_table(dl, g);

  int landed = 0, hits = 0;
  if (d.show_paths) {
    // Incoming part once per sample in grey, the return coloured by where it went.
    for (const auto& t : d.samples) {
      if (t.ball_path.size() < 2) continue;
      const int hit_index = t.hit ? std::clamp(static_cast<int>(std::lround(t.hit_time / t.dt)), 0,
                                               static_cast<int>(t.ball_path.size()) - 1)
                                  : static_cast<int>(t.ball_path.size()) - 1;
      std::vector<Eigen::Vector3f> incoming, returned;
      for (int i = 0; i <= hit_index; ++i) incoming.push_back(f(t.ball_path[static_cast<std::size_t>(i)]));
      for (std::size_t i = static_cast<std::size_t>(hit_index); i < t.ball_path.size(); ++i) {
        returned.push_back(f(t.ball_path[i]));
      }
      dl.polyline(incoming, kIncoming.with_alpha(140), 1.8f);
      dl.polyline(returned, returned_path_color(t).with_alpha(170), 1.8f);
      hits += t.hit ? 1 : 0;
      if (t.landed) {
        ++landed;
        dl.point(f(t.landing_point), returned_path_color(t), 7.0f, colors::kBlack);
      }
    }
  }
  if (!d.samples.empty()) {
    const Eigen::Vector3d tg = d.samples[0].target;
    const float s = 0.06f;
    const Eigen::Vector3f c = f(tg) + Eigen::Vector3f(0, 0, 0.004f);
    const Eigen::Vector3f d1(s, s, 0), d2(s, -s, 0);
    dl.line(Eigen::Vector3f(c - d1), Eigen::Vector3f(c + d1), kTarget, 3.0f);
    dl.line(Eigen::Vector3f(c - d2), Eigen::Vector3f(c + d2), kTarget, 3.0f);
  }
  if (d.animated >= 0 && d.animated < static_cast<int>(d.samples.size())) {
    const auto& t = d.samples[static_cast<std::size_t>(d.animated)];
    const int k = shown_step(t, d.step);
    if (k >= 0) {
      add_sphere(dl, t.ball_path[static_cast<std::size_t>(k)], t.ball_radius * 1.3, kBall, 14);
      if (static_cast<std::size_t>(k) < t.link_segments.size()) {
        const auto& links = t.link_segments[static_cast<std::size_t>(k)];
        for (std::size_t i = 0; i < links.size(); ++i) {
          const double r = i == 0 ? 0.07 : (i + 1 == links.size() ? 0.02 : 0.045);
          add_capsule(dl, links[i].first, links[i].second, r, i == 0 ? Color::rgb(0x505058) : kRobot);
        }
      }
      if (static_cast<std::size_t>(k) < t.racket_poses.size()) {
        add_disc(dl, t.racket_poses[static_cast<std::size_t>(k)], t.racket_radius, 0.012, Color::rgb(0xc81e1e),
                 Color::rgb(0x202020));
      }
    }
  }

  // Tick labels along the near edges of the floor grid give the scene its scale.
  dl.begin_overlay(panel);
  auto label = [&](const Eigen::Vector3d& p, const std::string& s) {
    const Eigen::Vector3f q = cam.to_pixel(p);
    if (q.z() > 0 && q.x() > cam.viewport.x && q.x() < cam.viewport.right() && q.y() < cam.viewport.bottom()) {
      font.draw(dl, {q.x(), q.y()}, s, {.size = 13, .color = Color::rgb(0x505050), .align_x = 0.5f, .align_y = 0.5f});
    }
  };
  for (int i = -6; i <= 6; i += 2) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%g", 0.5 * i);
    label({0.5 * i, -1.25, 0}, buf);
  }
  label({0.25, -1.55, 0}, "x [m]");
  for (int i = -2; i <= 2; i += 2) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%g", 0.5 * i);
    label({2.95, 0.5 * i, 0}, buf);
  }
  label({3.3, 0, 0}, "y [m]");
  draw_title(dl, font, panel, d.title);
  std::vector<LegendEntry> legend = {
      {LegendEntry::Kind::kLine, "incoming ball", kIncoming},
      {LegendEntry::Kind::kLine, "returned, lands on the opponent half", Color::rgb(0x1f77b4)},
      {LegendEntry::Kind::kLine, "returned, misses", Color::rgb(0xd62728)},
      {LegendEntry::Kind::kPoint, "landing points", Color::rgb(0x1f77b4), colors::kBlack},
      {LegendEntry::Kind::kLine, "target", kTarget}};
  if (d.animated >= 0) legend.push_back({LegendEntry::Kind::kBox, "robot and racket (one rollout)", kRobot});
  draw_legend(dl, font, cam.viewport, legend, 1);
  if (!d.samples.empty()) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%d samples, %d hit, %d landed", static_cast<int>(d.samples.size()), hits, landed);
    font.draw(dl, {cam.viewport.x + 10, cam.viewport.bottom() - 8}, buf, {.size = 14, .align_y = 1.0f});
  }
}

}  // namespace es::ui
