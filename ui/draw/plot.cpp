#include "ui/draw/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace es::ui {

Rect plot_area(const Rect& p, const PlotStyle& s) {
  return p.inset(s.margin_left, s.margin_top, s.margin_right, s.margin_bottom);
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double raw = (hi - lo) / std::max(2, target);  // at least two: every axis has a scale
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / mag;
  const double step = (r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10) * mag;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step) {
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  }
  return ticks;
}

std::string tick_label(double v, double step) {
  char buf[32];
  const double a = std::abs(step);
  if (a >= 1e5 || (a > 0 && a < 1e-3)) {
    std::snprintf(buf, sizeof buf, "%.1e", v);
  } else {
    const int decimals = a >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(a) - 1e-9));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  }
  std::string s = buf;
  if (s.rfind("-", 0) == 0) s = "\u2212" + s.substr(1);  // a real minus sign
  return s;
}

std::string scientific_label(double v) {
  if (v == 0) return "0";
  const int e = static_cast<int>(std::floor(std::log10(std::abs(v)) + 1e-9));
  const double m = v / std::pow(10.0, e);
  char buf[48];
  if (std::abs(m - std::round(m)) < 0.05) {
    std::snprintf(buf, sizeof buf, "%.0fe%d", std::round(m), e);
  } else {
    std::snprintf(buf, sizeof buf, "%.1fe%d", m, e);
  }
  std::string s = buf;
  for (std::size_t p = s.find('-'); p != std::string::npos; p = s.find('-', p)) s.replace(p, 1, "\u2212");
  return s;
}

namespace {
double tick_step(const std::vector<double>& t) {
  return t.size() > 1 ? t[1] - t[0] : 1.0;
}
}  // namespace

void draw_grid(DrawList& dl, const Camera2D& cam, const std::vector<std::pair<double, std::string>>* y_ticks) {
  const Rect& a = cam.viewport;
  const Eigen::Vector2d lo = cam.lo(), hi = cam.hi();
  for (double t : nice_ticks(lo.x(), hi.x(), static_cast<int>(a.w / 90))) {
    const float x = cam.to_pixel({t, 0}).x();
    dl.line(Eigen::Vector2f(x, a.y), Eigen::Vector2f(x, a.bottom()), colors::kGrid, 1.0f);
  }
  std::vector<double> yt;
  if (y_ticks) {
    for (const auto& t : *y_ticks) yt.push_back(t.first);
  } else {
    yt = nice_ticks(lo.y(), hi.y(), static_cast<int>(a.h / 70));
  }
  for (double t : yt) {
    const float y = cam.to_pixel({0, t}).y();
    dl.line(Eigen::Vector2f(a.x, y), Eigen::Vector2f(a.right(), y), colors::kGrid, 1.0f);
  }
}

void draw_axes(DrawList& dl, const Font& font, const Camera2D& cam, const AxesLabels& labels, const PlotStyle& s) {
  const Rect& a = cam.viewport;
  const Eigen::Vector2d lo = cam.lo(), hi = cam.hi();
  dl.rect_outline(a.x, a.y, a.right(), a.bottom(), colors::kAxis, 1.2f);
  const auto xt = nice_ticks(lo.x(), hi.x(), static_cast<int>(a.w / 90));
  for (double t : xt) {
    const float x = cam.to_pixel({t, 0}).x();
    dl.line(Eigen::Vector2f(x, a.bottom()), Eigen::Vector2f(x, a.bottom() + 5), colors::kAxis, 1.2f);
    if (labels.x_tick_labels) {
      const std::string text = labels.x_log10 ? scientific_label(std::pow(10.0, t)) : tick_label(t, tick_step(xt));
      font.draw(dl, {x, a.bottom() + 8}, text, {.size = s.tick_text, .align_x = 0.5f});
    }
  }
  std::vector<std::pair<double, std::string>> yt = labels.y_ticks;
  if (yt.empty()) {
    const auto nt = nice_ticks(lo.y(), hi.y(), static_cast<int>(a.h / 70));
    for (double t : nt) yt.emplace_back(t, tick_label(t, tick_step(nt)));
  }
  float widest = 0;
  for (const auto& [t, text] : yt) {
    const float y = cam.to_pixel({0, t}).y();
    dl.line(Eigen::Vector2f(a.x - 5, y), Eigen::Vector2f(a.x, y), colors::kAxis, 1.2f);
    widest = std::max(widest, font.measure(text, s.tick_text).x());
    font.draw(dl, {a.x - 8, y}, text, {.size = s.tick_text, .align_x = 1.0f, .align_y = 0.5f});
  }
  if (!labels.x.empty()) {
    font.draw(dl, {a.x + 0.5f * a.w, a.bottom() + 30}, labels.x, {.size = s.label_text, .align_x = 0.5f});
  }
  if (!labels.y.empty()) {
    // Centred on the axes, it may reach 20 px past their top and bottom (into the title's and
    // the x labels' rows); a longer label on small axes (the window's plots) is set smaller, to
    // 60% of its size at least, rather than cut off by the panel.
    const float room = a.h + 40.0f;
    const float length = font.measure(labels.y, s.label_text).x();
    const float size = length > room ? std::max(0.6f * s.label_text, s.label_text * room / length) : s.label_text;
    font.draw(dl, {a.x - 14 - widest, a.y + 0.5f * a.h}, labels.y,
              {.size = size, .align_x = 0.5f, .align_y = 1.0f, .angle = std::numbers::pi_v<float> / 2});
  }
  if (!labels.title.empty()) {
    font.draw(dl, {a.x + 0.5f * a.w, a.y - 12}, labels.title, {.size = s.title_text, .align_x = 0.5f, .align_y = 1.0f});
  }
}

void draw_title(DrawList& dl, const Font& font, const Rect& panel, const std::string& title, const PlotStyle& s) {
  font.draw(dl, {panel.x + 0.5f * panel.w, panel.y + 10}, title, {.size = s.title_text, .align_x = 0.5f});
}

void draw_marker(DrawList& dl, const Eigen::Vector2f& c, Marker marker, float size, Color color, bool hollow,
                 Color outline) {
  const float r = 0.5f * size;
  std::vector<Eigen::Vector2f> shape;
  switch (marker) {
    case Marker::kCircle:
      for (int i = 0; i < 24; ++i) {
        const float a = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / 24.0f;
        shape.push_back(c + r * Eigen::Vector2f(std::cos(a), std::sin(a)));
      }
      break;
    case Marker::kSquare:
      shape = {c + Eigen::Vector2f(-0.85f * r, -0.85f * r), c + Eigen::Vector2f(0.85f * r, -0.85f * r),
               c + Eigen::Vector2f(0.85f * r, 0.85f * r), c + Eigen::Vector2f(-0.85f * r, 0.85f * r)};
      break;
    case Marker::kTriangle:
      shape = {c + Eigen::Vector2f(0, -1.1f * r), c + Eigen::Vector2f(1.0f * r, 0.75f * r),
               c + Eigen::Vector2f(-1.0f * r, 0.75f * r)};
      break;
    case Marker::kCross:
    case Marker::kTick:
      break;
    case Marker::kDiamond:
      shape = {c + Eigen::Vector2f(0, -1.1f * r), c + Eigen::Vector2f(1.1f * r, 0), c + Eigen::Vector2f(0, 1.1f * r),
               c + Eigen::Vector2f(-1.1f * r, 0)};
      break;
  }
  if (marker == Marker::kCross) {
    dl.line(Eigen::Vector2f(c + Eigen::Vector2f(-r, -r)), Eigen::Vector2f(c + Eigen::Vector2f(r, r)), color, 2.5f);
    dl.line(Eigen::Vector2f(c + Eigen::Vector2f(-r, r)), Eigen::Vector2f(c + Eigen::Vector2f(r, -r)), color, 2.5f);
    return;
  }
  if (marker == Marker::kTick) {
    dl.line(Eigen::Vector2f(c + Eigen::Vector2f(0, -r)), Eigen::Vector2f(c + Eigen::Vector2f(0, r)), color, 2.0f);
    return;
  }
  if (hollow) {
    dl.polyline(shape, colors::kWhite, 4.0f, true);  // a halo keeps the outline legible over data
    dl.polyline(shape, color, 2.0f, true);
    return;
  }
  for (std::size_t i = 1; i + 1 < shape.size(); ++i) {
    dl.triangle(Eigen::Vector3f(shape[0].x(), shape[0].y(), 0), Eigen::Vector3f(shape[i].x(), shape[i].y(), 0),
                Eigen::Vector3f(shape[i + 1].x(), shape[i + 1].y(), 0), color);
  }
  if (outline.a > 0) dl.polyline(shape, outline, 1.0f, true);
}

namespace {
constexpr float kLegendText = 14, kLegendRow = 20, kLegendSwatch = 26, kLegendPad = 8;
}  // namespace

Rect legend_rect(const Font& font, const Rect& area, const std::vector<LegendEntry>& entries, int corner) {
  float w = 0;
  for (const auto& e : entries) w = std::max(w, font.measure(e.label, kLegendText).x());
  w += kLegendSwatch + 3 * kLegendPad;
  const float h = kLegendRow * static_cast<float>(entries.size()) + kLegendPad;
  const float x = (corner == 1 || corner == 3) ? area.right() - w - 10 : area.x + 10;
  const float y = (corner <= 1) ? area.y + 10 : area.bottom() - h - 10;
  return {x, y, w, h};
}

int emptiest_corner(const Font& font, const Rect& area, const std::vector<LegendEntry>& entries,
                    const std::vector<Eigen::Vector2f>& occupied, const std::vector<int>& preference) {
  int best = preference.empty() ? 1 : preference.front();
  std::size_t best_count = std::numeric_limits<std::size_t>::max();
  for (const int corner : preference) {
    // A margin around the box: data just beside a legend reads as covered.
    const Rect r = legend_rect(font, area, entries, corner).inset(-6, -6, -6, -6);
    std::size_t count = 0;
    for (const auto& p : occupied) {
      if (p.x() >= r.x && p.x() <= r.right() && p.y() >= r.y && p.y() <= r.bottom()) ++count;
    }
    if (count < best_count) {
      best = corner;
      best_count = count;
    }
  }
  return best;
}

namespace {
void draw_swatch(DrawList& dl, const LegendEntry& e, float sx, float cy) {
  switch (e.kind) {
    case LegendEntry::Kind::kLine:
      dl.line(Eigen::Vector2f(sx, cy), Eigen::Vector2f(sx + kLegendSwatch, cy), e.color, 2.5f);
      break;
    case LegendEntry::Kind::kPoint:
      dl.point(Eigen::Vector2f(sx + kLegendSwatch * 0.5f, cy), e.color, 9.0f, e.outline);
      break;
    case LegendEntry::Kind::kBox:
      dl.rect_filled(sx + 4, cy - 6, sx + kLegendSwatch - 4, cy + 6, e.color);
      break;
    case LegendEntry::Kind::kMarker:
      if (e.line_too) dl.line(Eigen::Vector2f(sx, cy), Eigen::Vector2f(sx + kLegendSwatch, cy), e.color, 1.8f);
      draw_marker(dl, {sx + kLegendSwatch * 0.5f, cy}, e.marker, 11.0f, e.color, e.hollow, e.outline);
      break;
  }
}
}  // namespace

bool legend_fits(const Font& font, const Rect& area, const std::vector<LegendEntry>& entries) {
  const Rect r = legend_rect(font, area, entries, 1);
  return r.w + 20 <= 0.8f * area.w && r.h + 20 <= 0.6f * area.h;
}

void draw_legend_row(DrawList& dl, const Font& font, const Eigen::Vector2f& at,
                     const std::vector<LegendEntry>& entries) {
  float x = at.x();
  for (const auto& e : entries) {
    draw_swatch(dl, e, x, at.y());
    font.draw(dl, {x + kLegendSwatch + 6, at.y()}, e.label, {.size = kLegendText, .align_y = 0.5f});
    x += kLegendSwatch + 6 + font.measure(e.label, kLegendText).x() + 18;
  }
}

void draw_legend(DrawList& dl, const Font& font, const Rect& area, const std::vector<LegendEntry>& entries,
                 int corner) {
  if (entries.empty()) return;
  const Rect box = legend_rect(font, area, entries, corner);
  const float x = box.x, y = box.y;
  dl.rect_filled(x, y, box.right(), box.bottom(), colors::kWhite.with_alpha(225));
  dl.rect_outline(x, y, box.right(), box.bottom(), Color::rgb(0xb0b0b0), 1.0f);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    const float cy = y + kLegendPad * 0.5f + kLegendRow * (static_cast<float>(i) + 0.5f);
    const float sx = x + kLegendPad;
    draw_swatch(dl, e, sx, cy);
    font.draw(dl, {sx + kLegendSwatch + kLegendPad, cy}, e.label, {.size = kLegendText, .align_y = 0.5f});
  }
}

void draw_colorbar(DrawList& dl, const Font& font, const Rect& bar, double lo, double hi, const std::string& label,
                   Color (*map)(double), bool log10_ticks) {
  const int steps = 64;
  for (int i = 0; i < steps; ++i) {
    const float y0 = bar.bottom() - bar.h * static_cast<float>(i) / steps;
    const float y1 = bar.bottom() - bar.h * static_cast<float>(i + 1) / steps;
    dl.rect_filled(bar.x, y1, bar.right(), y0, map((i + 0.5) / steps));
  }
  dl.rect_outline(bar.x, bar.y, bar.right(), bar.bottom(), colors::kAxis, 1.0f);
  std::vector<double> ticks;
  if (log10_ticks) {
    for (double t = std::ceil(lo); t <= hi; t += 1) ticks.push_back(t);
  } else {
    ticks = nice_ticks(lo, hi, 5);
  }
  for (double t : ticks) {
    const float y = bar.bottom() - static_cast<float>((t - lo) / (hi - lo)) * bar.h;
    dl.line(Eigen::Vector2f(bar.right(), y), Eigen::Vector2f(bar.right() + 4, y), colors::kAxis, 1.0f);
    char text[32];
    if (log10_ticks) std::snprintf(text, sizeof text, "%g", std::pow(10.0, t));
    const std::string tick = log10_ticks ? std::string(text) : tick_label(t, tick_step(ticks));
    font.draw(dl, {bar.right() + 7, y}, tick, {.size = 13, .align_y = 0.5f});
  }
  font.draw(dl, {bar.x, bar.y - 8}, label, {.size = 14, .align_y = 1.0f});
}

void draw_grid_cells(DrawList& dl, const OutcomeGrid& grid, const std::function<Color(Eigen::Index)>& color) {
  const Vec size = grid.cell_size();
  const float wx = static_cast<float>(size[0]), wy = static_cast<float>(size[1]);
  for (Eigen::Index k = 0; k < grid.points.rows(); ++k) {
    const Color c = color(k);
    if (c.a == 0) continue;
    const float x0 = static_cast<float>(grid.points(k, 0)) - 0.5f * wx;
    const float y0 = static_cast<float>(grid.points(k, 1)) - 0.5f * wy;
    dl.rect_filled(x0, y0, x0 + wx, y0 + wy, c);
  }
}

}  // namespace es::ui
