#include "ui/views/outcome_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/outcomes/rbf_features.hpp"
#include "ui/draw/plot.hpp"

namespace es::ui {
namespace {

constexpr float kColorbarGap = 70;  // room right of a 2-D plot for the colour bar
const Color kSample = colors::kWhite;
const Color kCentre = Color::rgb(0xff2d2d);
const Color kBar = Color::rgb(0x6baed6);

bool has_density(const OutcomeViewData& d) {
  if (!d.update || !(d.update->beta > 0) || d.update->mu.size() == 0) return false;
  // Finite spaces use one indicator feature per class, continuous ones RBF centres.
  return d.finite ? d.update->mu.size() == static_cast<Eigen::Index>(d.class_labels.size())
                  : d.update->centers.rows() == d.update->mu.size();
}

std::string axis_label(const OutcomeViewData& d, std::size_t i) {
  std::string s = i < d.axis_names.size() ? d.axis_names[i] : "o";
  return d.unit.empty() ? s : s + " [" + d.unit + "]";
}

// The colour scale of a density map: p/max on a linear scale, or log10(p/max) over kLogDecades
// decades when the linear one would leave the map dark: a density peaked in a few cells (or
// pushed to the border of the domain by a large mu) has p/max below 0.05 on most of the domain,
// which the linear scale draws in one colour.
constexpr double kLogDecades = 3.0;
struct DensityScale {
  bool log = false;
  double value(double log_ratio) const {  // log_ratio = ln(p/max) <= 0, mapped to [0, 1]
    return log ? std::clamp(1.0 + log_ratio / (std::log(10.0) * kLogDecades), 0.0, 1.0) : std::exp(log_ratio);
  }
};

// The density over the camera's view (140 cells per axis), relative to its maximum inside the
// update's integration domain, and the scale it is drawn on.
struct DensityMap {
  OutcomeGrid grid;
  Vec log_ratio;  // ln(p/max); -inf outside the domain
  DensityScale scale;
};

DensityMap density_map(const OutcomeViewData& d, const Camera2D& cam) {
  DensityMap m{OutcomeGrid::make(cam.lo(), cam.hi(), 140), Vec(), {}};
  const Vec logp = outcome_log_density(*d.update, m.grid.points);
  // The density is defined on the update's integration domain (eq. 7's integral) only: outside
  // it the features fade to zero and exp(-mu.phi/beta) is no density of anything, so the map is
  // drawn, and scaled to its maximum, inside the domain.
  const LastUpdate& u = *d.update;
  const bool bounded = u.domain_lo.size() == 2 && u.domain_hi.size() == 2;
  auto inside = [&](Eigen::Index k) {
    const auto o = m.grid.points.row(k).transpose();
    return !bounded || ((o.array() >= u.domain_lo.array()).all() && (o.array() <= u.domain_hi.array()).all());
  };
  double top = -std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < logp.size(); ++k) {
    if (inside(k)) top = std::max(top, logp[k]);
  }
  m.log_ratio = Vec::Constant(logp.size(), -std::numeric_limits<double>::infinity());
  Eigen::Index cells = 0, visible = 0;
  for (Eigen::Index k = 0; k < logp.size(); ++k) {
    if (!inside(k)) continue;
    m.log_ratio[k] = logp[k] - top;
    ++cells;
    visible += m.log_ratio[k] > std::log(0.05);
  }
  m.scale.log = cells > 0 && 10 * visible < cells;
  return m;
}

void draw_heatmap(DrawList& dl, const DensityMap& m) {
  draw_grid_cells(dl, m.grid, [&](Eigen::Index k) {
    return std::isfinite(m.log_ratio[k]) ? viridis(m.scale.value(m.log_ratio[k])) : colors::kTransparent;
  });
}

// The samples' extent in world units (0 x 0 without samples).
Eigen::Vector2d sample_extent(const OutcomeViewData& d) {
  if (d.points.rows() == 0 || d.points.cols() < 2) return Eigen::Vector2d::Zero();
  return (d.points.leftCols(2).colwise().maxCoeff() - d.points.leftCols(2).colwise().minCoeff()).transpose();
}

// Samples that have collapsed to a dot: all within a few pixels.
bool collapsed(const OutcomeViewData& d, const Camera2D& cam) {
  if (d.points.rows() < 2) return false;
  const Eigen::Vector2d e = sample_extent(d);
  return e.x() * cam.pixels_per_unit.x() < 10 && e.y() * cam.pixels_per_unit.y() < 10;
}

std::string length_text(double v, const std::string& unit) {
  char buf[40];
  if (v >= 0.01 && v < 1000) {
    std::snprintf(buf, sizeof buf, "%.3g", v);
  } else {
    const int e = static_cast<int>(std::floor(std::log10(v) + 1e-9));
    const double m = v / std::pow(10.0, e);
    std::snprintf(buf, sizeof buf, "%ge%d", std::round(m * 10) / 10, e);
  }
  std::string s = buf;
  for (std::size_t p = s.find('-'); p != std::string::npos; p = s.find('-', p)) s.replace(p, 1, "\u2212");
  return unit.empty() ? s : s + " " + unit;
}

// An inset zoomed to the samples' extent (equal scales), in the corner of the axes farthest from
// them and from the legend, a box around the samples in the main plot, and a scale bar.
void draw_inset(DrawList& dl, const OutcomeViewData& d, const Camera2D& cam, const Font& font, const Rect& legend,
                const std::vector<Eigen::Vector2f>& occupied) {
  const Rect& a = cam.viewport;
  const float side = std::min(230.0f, 0.42f * std::min(a.w, a.h));
  const Rect candidates[] = {{a.right() - side - 12, a.bottom() - side - 12, side, side},
                             {a.x + 12, a.bottom() - side - 12, side, side},
                             {a.right() - side - 12, a.y + 12, side, side},
                             {a.x + 12, a.y + 12, side, side}};
  const auto overlaps = [](const Rect& p, const Rect& q) {
    return p.x < q.right() && q.x < p.right() && p.y < q.bottom() && q.y < p.bottom();
  };
  Rect box = candidates[0];
  float best = -1;
  const Eigen::Vector2f dot = cam.to_pixel({d.points(0, 0), d.points(0, 1)});
  for (const Rect& c : candidates) {
    if (overlaps(c, legend)) continue;
    bool covers = false;
    for (const auto& p : occupied)
      covers = covers || (p.x() >= c.x - 8 && p.x() <= c.right() + 8 && p.y() >= c.y - 8 && p.y() <= c.bottom() + 8);
    if (covers) continue;
    const float dist = (Eigen::Vector2f(c.x + 0.5f * c.w, c.y + 0.5f * c.h) - dot).norm();
    if (dist > best) best = dist, box = c;
  }
  const Eigen::Vector2d lo = d.points.leftCols(2).colwise().minCoeff().transpose();
  const Eigen::Vector2d hi = d.points.leftCols(2).colwise().maxCoeff().transpose();
  Eigen::Vector2d e = hi - lo;
  const double span = std::max({e.x(), e.y(), 1e-12 * std::max(1.0, lo.norm())});
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  const Rect inner = box.inset(10, 26, 10, 30);
  const Camera2D zoom = Camera2D::fit(inner, mid - Eigen::Vector2d::Constant(0.6 * span),
                                      mid + Eigen::Vector2d::Constant(0.6 * span), true);
  // The samples' place in the main plot, and a leader to the inset.
  const Eigen::Vector2f p0 = cam.to_pixel(lo), p1 = cam.to_pixel(hi);
  const float cx = 0.5f * (p0.x() + p1.x()), cy = 0.5f * (p0.y() + p1.y());
  const Color ink = Color::rgb(0x303030);
  dl.begin_overlay(a);
  dl.rect_outline(cx - 9, cy - 9, cx + 9, cy + 9, colors::kWhite, 3.0f);
  dl.rect_outline(cx - 9, cy - 9, cx + 9, cy + 9, ink, 1.5f);
  const Eigen::Vector2f target(std::clamp(cx, box.x, box.right()), std::clamp(cy, box.y, box.bottom()));
  dl.line(Eigen::Vector2f(cx, cy), target, ink.with_alpha(160), 1.2f);
  dl.begin_overlay(a);
  dl.rect_filled(box.x, box.y, box.right(), box.bottom(), colors::kWhite.with_alpha(240));
  dl.rect_outline(box.x, box.y, box.right(), box.bottom(), ink, 1.5f);
  dl.begin_overlay(inner);
  for (Eigen::Index i = 0; i < d.points.rows(); ++i) {
    dl.point(zoom.to_pixel({d.points(i, 0), d.points(i, 1)}), Color::rgb(0x1f77b4), 7.0f, colors::kBlack);
  }
  dl.begin_overlay(a);
  // Scale bar: 1, 2 or 5 times a power of ten, about a third of the inset.
  const double target_len = 0.35 * inner.w / zoom.pixels_per_unit.x();
  const double mag = std::pow(10.0, std::floor(std::log10(target_len)));
  const double r = target_len / mag;
  const double len = (r < 2 ? 1 : r < 5 ? 2 : 5) * mag;
  const float bar_px = static_cast<float>(len * zoom.pixels_per_unit.x());
  const float bx = box.x + 12, by = box.bottom() - 14;
  dl.line(Eigen::Vector2f(bx, by), Eigen::Vector2f(bx + bar_px, by), ink, 2.5f);
  dl.line(Eigen::Vector2f(bx, by - 4), Eigen::Vector2f(bx, by + 4), ink, 1.5f);
  dl.line(Eigen::Vector2f(bx + bar_px, by - 4), Eigen::Vector2f(bx + bar_px, by + 4), ink, 1.5f);
  font.draw(dl, {bx + bar_px + 6, by}, length_text(len, d.unit), {.size = 13, .align_y = 0.5f});
  const double factor = zoom.pixels_per_unit.x() / cam.pixels_per_unit.x();
  font.draw(dl, {box.x + 8, box.y + 6}, "samples, zoomed \u00d7" + length_text(factor, ""), {.size = 13});
}

void draw_2d(DrawList& dl, const OutcomeViewData& d, const Camera2D& cam, const Rect& panel, const Font& font) {
  dl.begin_overlay(panel);
  const bool density = has_density(d);
  if (!density) draw_grid(dl, cam);
  dl.begin_layer(cam.transform(), cam.viewport);
  DensityMap map;
  if (density) {
    map = density_map(d, cam);
    draw_heatmap(dl, map);
  }
  if (d.lo.size() == 2 && d.hi.size() == 2) {
    // The bounded outcome domain of the task.
    dl.rect_outline(static_cast<float>(d.lo.x()), static_cast<float>(d.lo.y()), static_cast<float>(d.hi.x()),
                    static_cast<float>(d.hi.y()), density ? colors::kWhite.with_alpha(160) : colors::kAxis, 1.5f);
  }
  for (Eigen::Index i = 0; i < d.points.rows(); ++i) {
    dl.point(Eigen::Vector3f(static_cast<float>(d.points(i, 0)), static_cast<float>(d.points(i, 1)), 0),
             density ? kSample : Color::rgb(0x1f77b4), 7.0f, colors::kBlack);
  }
  if (d.update) {
    const Mat& c = d.update->centers;
    const float px = static_cast<float>(1.0 / cam.pixels_per_unit.x()),
                py = static_cast<float>(1.0 / cam.pixels_per_unit.y());
    for (Eigen::Index k = 0; k < c.rows() && c.cols() == 2; ++k) {
      const float x = static_cast<float>(c(k, 0)), y = static_cast<float>(c(k, 1));
      dl.line(Eigen::Vector3f(x - 6 * px, y - 6 * py, 0), Eigen::Vector3f(x + 6 * px, y + 6 * py, 0), kCentre, 2.5f);
      dl.line(Eigen::Vector3f(x - 6 * px, y + 6 * py, 0), Eigen::Vector3f(x + 6 * px, y - 6 * py, 0), kCentre, 2.5f);
    }
  }
  dl.begin_overlay(panel);
  draw_axes(dl, font, cam, {axis_label(d, 0), axis_label(d, 1), d.title});
  std::vector<LegendEntry> legend = {
      {LegendEntry::Kind::kPoint, "outcomes of the samples", density ? kSample : Color::rgb(0x1f77b4), colors::kBlack}};
  if (d.update && d.update->centers.rows() > 0) {
    LegendEntry centres{LegendEntry::Kind::kMarker, "feature centres", kCentre};
    centres.marker = Marker::kCross;
    legend.push_back(centres);
  }
  std::vector<Eigen::Vector2f> occupied;
  for (Eigen::Index i = 0; i < d.points.rows(); ++i) occupied.push_back(cam.to_pixel({d.points(i, 0), d.points(i, 1)}));
  // The bright part of the density map is data too: a peak the legend covered (a density pushed
  // to the border of its domain) would leave the map dark everywhere else.
  for (Eigen::Index k = 0; k < map.log_ratio.size(); ++k) {
    if (std::isfinite(map.log_ratio[k]) && map.scale.value(map.log_ratio[k]) > 0.5) {
      occupied.push_back(cam.to_pixel({map.grid.points(k, 0), map.grid.points(k, 1)}));
    }
  }
  const int corner = emptiest_corner(font, cam.viewport, legend, occupied, {0, 1, 2, 3});
  draw_legend(dl, font, cam.viewport, legend, corner);
  if (collapsed(d, cam)) draw_inset(dl, d, cam, font, legend_rect(font, cam.viewport, legend, corner), occupied);
  if (density) {
    const Rect& a = cam.viewport;
    if (map.scale.log) {
      draw_colorbar(dl, font, Rect{a.right() + 18, a.y + 24, 16, a.h - 24}, -kLogDecades, 0.0, "p(o)/max", viridis,
                    /*log10_ticks=*/true);
    } else {
      draw_colorbar(dl, font, Rect{a.right() + 18, a.y + 24, 16, a.h - 24}, 0.0, 1.0, "p(o)/max", viridis);
    }
  }
}

// Histogram of 1-D outcomes (or class counts), with the learned density scaled to the counts.
void draw_1d(DrawList& dl, const OutcomeViewData& d, const Camera2D& cam, const Rect& panel, const Font& font,
             const std::vector<double>& edges, const std::vector<double>& counts) {
  dl.begin_overlay(panel);
  draw_grid(dl, cam);
  dl.begin_layer(cam.transform(), cam.viewport);
  for (std::size_t b = 0; b < counts.size(); ++b) {
    if (counts[b] <= 0) continue;
    const double w = edges[b + 1] - edges[b];
    const float x0 = static_cast<float>(edges[b] + (d.finite ? 0.1 * w : 0.0));
    const float x1 = static_cast<float>(edges[b + 1] - (d.finite ? 0.1 * w : 0.0));
    dl.rect_filled(x0, 0, x1, static_cast<float>(counts[b]), kBar);
    dl.rect_outline(x0, 0, x1, static_cast<float>(counts[b]), Color::rgb(0x2171b5), 1.0f);
  }
  const bool density = has_density(d);
  if (density) {
    // Scale the normalised density so that its area equals the number of samples.
    const double n = static_cast<double>(d.points.rows());
    if (d.finite) {
      Mat classes(static_cast<Eigen::Index>(counts.size()), 1);
      for (Eigen::Index c = 0; c < classes.rows(); ++c) classes(c, 0) = static_cast<double>(c);
      const Vec logp = outcome_log_density(*d.update, classes);
      const Vec p = (logp.array() - logp.maxCoeff()).exp();
      const double z = p.sum();
      for (Eigen::Index c = 0; c < classes.rows(); ++c) {
        dl.point(Eigen::Vector3f(static_cast<float>(c), static_cast<float>(n * p[c] / z), 0), kCentre, 9.0f,
                 colors::kBlack);
      }
    } else {
      const int m = 300;
      const double lo = edges.front(), hi = edges.back();
      Mat xs(m, 1);
      for (int i = 0; i < m; ++i) xs(i, 0) = lo + (i + 0.5) * (hi - lo) / m;
      const Vec logp = outcome_log_density(*d.update, xs);
      const Vec p = (logp.array() - logp.maxCoeff()).exp();
      const double z = p.sum() * (hi - lo) / m;
      const double bin = edges[1] - edges[0];
      std::vector<Eigen::Vector3f> curve;
      for (int i = 0; i < m; ++i) {
        curve.emplace_back(static_cast<float>(xs(i, 0)), static_cast<float>(n * bin * p[i] / z), 0.0f);
      }
      dl.polyline(curve, kCentre, 2.5f);
    }
  }
  if (d.update && !d.finite) {
    const float py = static_cast<float>(1.0 / cam.pixels_per_unit.y());
    for (Eigen::Index k = 0; k < d.update->centers.rows(); ++k) {
      const float x = static_cast<float>(d.update->centers(k, 0));
      dl.line(Eigen::Vector3f(x, 0, 0), Eigen::Vector3f(x, 10 * py, 0), Color::rgb(0x202020), 2.0f);
    }
  }
  dl.begin_overlay(panel);
  AxesLabels labels{d.finite ? "" : axis_label(d, 0), "samples", d.title, !d.finite};
  draw_axes(dl, font, cam, labels);
  if (d.finite) {
    const Rect& a = cam.viewport;
    for (std::size_t c = 0; c < d.class_labels.size(); ++c) {
      const float x = cam.to_pixel({static_cast<double>(c), 0}).x();
      font.draw(dl, {x, a.bottom() + 8}, d.class_labels[c], {.size = 14, .align_x = 0.5f});
    }
  }
  std::vector<LegendEntry> legend = {
      {LegendEntry::Kind::kBox, d.finite ? "samples per class" : "samples per bin", kBar}};
  if (density) {
    legend.push_back({d.finite ? LegendEntry::Kind::kPoint : LegendEntry::Kind::kLine, "learned density p(o) (scaled)",
                      kCentre, colors::kBlack});
  }
  if (d.update && !d.finite && d.update->centers.rows() > 0) {
    LegendEntry centres{LegendEntry::Kind::kMarker, "feature centres (ticks on the axis)", Color::rgb(0x202020)};
    centres.marker = Marker::kTick;
    legend.push_back(centres);
  }
  // The corner whose box covers the fewest bars (sampled up their height).
  std::vector<Eigen::Vector2f> occupied;
  for (std::size_t b = 0; b < counts.size(); ++b) {
    for (int k = 0; k <= 8; ++k) {
      for (const double x : {edges[b], 0.5 * (edges[b] + edges[b + 1]), edges[b + 1]}) {
        if (counts[b] > 0) occupied.push_back(cam.to_pixel({x, counts[b] * k / 8.0}));
      }
    }
  }
  draw_legend(dl, font, cam.viewport, legend, emptiest_corner(font, cam.viewport, legend, occupied, {1, 0, 3, 2}));
}

struct Histogram {
  std::vector<double> edges, counts;
};

Histogram histogram(const OutcomeViewData& d) {
  Histogram h;
  if (d.finite) {
    const int classes = std::max<int>(static_cast<int>(d.class_labels.size()),
                                      d.points.rows() ? static_cast<int>(d.points.col(0).maxCoeff()) + 1 : 1);
    for (int c = 0; c <= classes; ++c) h.edges.push_back(c - 0.5);
    h.counts.assign(static_cast<std::size_t>(classes), 0.0);
    for (Eigen::Index i = 0; i < d.points.rows(); ++i) {
      const int c = static_cast<int>(std::lround(d.points(i, 0)));
      if (c >= 0 && c < classes) h.counts[static_cast<std::size_t>(c)] += 1;
    }
    return h;
  }
  double lo = d.lo.size() ? d.lo[0] : d.points.col(0).minCoeff();
  double hi = d.hi.size() ? d.hi[0] : d.points.col(0).maxCoeff();
  if (d.points.rows()) {
    lo = std::min(lo, d.points.col(0).minCoeff());
    hi = std::max(hi, d.points.col(0).maxCoeff());
  }
  if (!(hi > lo)) hi = lo + 1;
  const int bins = 30;
  for (int b = 0; b <= bins; ++b) h.edges.push_back(lo + (hi - lo) * b / bins);
  h.counts.assign(bins, 0.0);
  for (Eigen::Index i = 0; i < d.points.rows(); ++i) {
    const int b = std::clamp(static_cast<int>((d.points(i, 0) - lo) / (hi - lo) * bins), 0, bins - 1);
    h.counts[static_cast<std::size_t>(b)] += 1;
  }
  return h;
}

}  // namespace

void OutcomeViewData::describe(const OutcomeSpace& s) {
  finite = s.finite;
  class_labels = s.labels;
  unit = s.finite ? "" : s.unit;
  lo = s.lo;
  hi = s.hi;
  if (s.dim == 2) axis_names = {"x", "y"};
  if (s.dim == 1) axis_names = {s.name};
}

Vec outcome_log_density(const LastUpdate& u, const Mat& points) {
  if (!(u.beta > 0) || u.mu.size() == 0) return Vec();
  if (u.centers.rows() == u.mu.size() && u.centers.cols() == points.cols()) {
    const RbfFeatures phi(u.centers, u.bandwidths);
    return -(phi.evaluate(points) * u.mu) / u.beta;
  }
  // Finite spaces use indicator features: phi_c(o) = [o == c].
  Vec out(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const auto c = static_cast<Eigen::Index>(std::lround(points(i, 0)));
    out[i] = (c >= 0 && c < u.mu.size()) ? -u.mu[c] / u.beta : -1e300;
  }
  return out;
}

bool OutcomeView::density_on_log_scale(const OutcomeViewData& data, const Camera2D& cam) {
  if (!has_density(data) || data.finite || data.points.cols() == 1) return false;  // no 2-D map
  return density_map(data, cam).scale.log;
}

Camera2D OutcomeView::default_camera(const OutcomeViewData& d, const Rect& panel) {
  if (d.finite || d.points.cols() == 1) {
    const Histogram h = histogram(d);
    double top = std::max(1.0, *std::max_element(h.counts.begin(), h.counts.end()));
    if (has_density(d) && !d.finite) {
      // Make room for the peak of the scaled density curve drawn in draw_1d.
      const int m = 300;
      const double lo = h.edges.front(), hi = h.edges.back();
      Mat xs(m, 1);
      for (int i = 0; i < m; ++i) xs(i, 0) = lo + (i + 0.5) * (hi - lo) / m;
      const Vec logp = outcome_log_density(*d.update, xs);
      const Vec p = (logp.array() - logp.maxCoeff()).exp();
      const double z = p.sum() * (hi - lo) / m;
      top = std::max(top, static_cast<double>(d.points.rows()) * (h.edges[1] - h.edges[0]) / z);
    }
    top *= 1.25;
    return Camera2D::fit(plot_area(panel), {h.edges.front(), 0.0}, {h.edges.back(), top}, false);
  }
  Eigen::Vector2d lo(0, 0), hi(1, 1);
  if (d.lo.size() == 2 && d.hi.size() == 2) {
    lo = d.lo;
    hi = d.hi;
  } else if (d.points.rows()) {
    lo = d.points.colwise().minCoeff().transpose();
    hi = d.points.colwise().maxCoeff().transpose();
  }
  Rect area = plot_area(panel);
  if (has_density(d)) area.w -= kColorbarGap;
  return Camera2D::fit(area, lo, hi, true);
}

void OutcomeView::draw(DrawList& dl, const OutcomeViewData& d, const Camera2D& cam, const Rect& panel,
                       const Font& font) {
  if (d.finite || d.points.cols() == 1) {
    const Histogram h = histogram(d);
    draw_1d(dl, d, cam, panel, font, h.edges, h.counts);
  } else {
    draw_2d(dl, d, cam, panel, font);
  }
}

}  // namespace es::ui
