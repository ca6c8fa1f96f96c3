#include "ui/views/curves_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>

#include "ui/draw/plot.hpp"

namespace es::ui {
namespace {

std::string metric_label(const std::string& column) {
  if (column == "reward_mean") return "average reward [task units]";
  if (column == "policy_entropy") return "policy entropy [nats]";
  if (column == "outcome_entropy") return "outcome entropy [nats]";
  if (column == "outcome_entropy_knn") return "outcome entropy, k-NN [nats]";
  if (column == "outcome_area") return "outcome area [outcome units\u00b2]";
  return column;
}

// A run's curve as drawn: the mean and the band of one std, in axis units (symlog or linear).
struct Band {
  std::vector<double> iteration, lo, mid, hi;
};

// A symmetric log axis, y' = sign(y) log10(1 + |y| / c): used when a metric spans more than two
// decades between where the runs end and where they start (the reacher's reward starts near
// -2e5 and ends near -300; MORE takes 60 iterations to get there), so that the ends of all runs
// read apart. c is the power of ten at or below the smallest final |mean|.
struct SymLog {
  double c = 0;  // 0: linear
  double operator()(double y) const { return c > 0 ? std::copysign(std::log10(1 + std::abs(y) / c), y) : y; }
  double inverse(double t) const { return c > 0 ? std::copysign(c * (std::pow(10.0, std::abs(t)) - 1), t) : t; }
};

SymLog choose_scale(const CurvesData::Metric& m) {
  double top = 0, end = std::numeric_limits<double>::max();
  for (const auto& s : m.runs) {
    if (s.mean.size() < 20) return {};  // too short a run to tell a start from an end
    for (const double v : s.mean) top = std::max(top, std::abs(v));
    end = std::min(end, std::abs(s.mean.back()));
  }
  if (m.runs.empty() || !(end > 0) || !(top > 100 * end)) return {};
  return {std::pow(10.0, std::floor(std::log10(end)))};
}

// Ticks of a symlog axis over [lo, hi] (axis units): 0, and 1, 2 and 5 times the powers of ten
// from c on (only the powers when that gives too many), with labels.
std::vector<std::pair<double, std::string>> symlog_ticks(const SymLog& f, double lo, double hi, int target) {
  std::vector<std::pair<double, std::string>> ticks;
  const auto label = [](double v) {
    char buf[32];
    const double a = std::abs(v);
    if (a >= 1e4) {
      const int e = static_cast<int>(std::floor(std::log10(a) + 1e-9));
      std::snprintf(buf, sizeof buf, "%s%.0fe%d", v < 0 ? "\u2212" : "", a / std::pow(10.0, e), e);
    } else {
      std::snprintf(buf, sizeof buf, "%s%.0f", v < 0 ? "\u2212" : "", a);
    }
    return std::string(buf);
  };
  for (const bool dense : {true, false}) {
    ticks.clear();
    if (lo <= 0 && hi >= 0) ticks.emplace_back(0.0, "0");
    for (double p = f.c; p < 1e300; p *= 10) {
      bool any = false;
      for (const double k : dense ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
        for (const double v : {-k * p, k * p}) {
          const double t = f(v);
          if (t >= lo && t <= hi) ticks.emplace_back(t, label(v)), any = true;
        }
      }
      if (!any && f(p) > std::max(std::abs(lo), std::abs(hi))) break;
    }
    if (static_cast<int>(ticks.size()) <= target + 2) break;
  }
  std::sort(ticks.begin(), ticks.end());
  return ticks;
}

// The y axis of a metric: fitted to the iterations from `later` on when the early ones would
// take most of it, the start clipped and marked (draw_clip_marks); otherwise all of it.
struct YRange {
  double lo = 0, hi = 1;
  double full_lo = 0, full_hi = 1;  // what the whole run spans
  double later_from = 0;            // first iteration of the fit
  bool clipped() const { return full_lo < lo || full_hi > hi; }
};

YRange fit_y_range(const std::vector<Band>& bands, double later_from) {
  constexpr double kMax = std::numeric_limits<double>::max();
  double a = kMax, b = -kMax, la = kMax, lb = -kMax;
  for (const auto& s : bands) {
    for (std::size_t i = 0; i < s.iteration.size(); ++i) {
      a = std::min(a, s.lo[i]), b = std::max(b, s.hi[i]);
      if (s.iteration[i] >= later_from) la = std::min(la, s.lo[i]), lb = std::max(lb, s.hi[i]);
    }
  }
  YRange r;
  if (a > b) return r;
  r.full_lo = r.lo = a, r.full_hi = r.hi = b;
  r.later_from = later_from;
  if (!(r.hi > r.lo)) {
    r.lo -= 0.5, r.hi += 0.5;
    r.full_lo = r.lo, r.full_hi = r.hi;
    return r;
  }
  // Clip when the later iterations would get less than a fifth of the axis.
  if (la <= lb && (lb - la) * 5 < (b - a)) {
    const double room = std::max(lb - la, 1e-12 * std::max(std::abs(la), std::abs(lb)));
    // Some room beyond the later range, so that the clipped start is seen to come from outside.
    r.lo = std::max(a, la - 0.25 * room);
    r.hi = std::min(b, lb + 0.25 * room);
  }
  return r;
}

std::string compact_number(double v) {
  char buf[32];
  if (std::abs(v) >= 1e5 || (v != 0 && std::abs(v) < 1e-3)) {
    std::snprintf(buf, sizeof buf, "%.1e", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.4g", v);
  }
  std::string s = buf;
  if (s.rfind("-", 0) == 0) s = "\u2212" + s.substr(1);
  return s;
}

// Where a clipped curve leaves the axis: an arrow at the edge in the run's colour, and a line
// above the axes saying what was clipped and how far the start goes.
void draw_clip_marks(DrawList& dl, const Font& font, const Camera2D& cam, const std::vector<Band>& bands,
                     const YRange& r, const SymLog& f) {
  const Rect& a = cam.viewport;
  const Eigen::Vector2d lo = cam.lo(), hi = cam.hi();
  int last_clipped = -1;
  for (std::size_t k = 0; k < bands.size(); ++k) {
    const auto& s = bands[k];
    const Color c = series_color(static_cast<int>(k));
    for (std::size_t i = 0; i < s.iteration.size(); ++i) {
      const bool below = s.mid[i]<lo.y(), above = s.mid[i]> hi.y();
      if (!below && !above) continue;
      last_clipped = std::max(last_clipped, static_cast<int>(s.iteration[i]));
      // One arrow per clipped run, at its last clipped iteration before it enters the axis.
      if (i + 1 < s.iteration.size() && (s.mid[i + 1] < lo.y() || s.mid[i + 1] > hi.y())) continue;
      const float x = cam.to_pixel({s.iteration[i], 0}).x();
      const float y = below ? a.bottom() - 2 : a.y + 2, d = below ? -1.0f : 1.0f;
      dl.triangle(Eigen::Vector3f(x, y, 0), Eigen::Vector3f(x - 6, y + d * 11, 0),
                  Eigen::Vector3f(x + 6, y + d * 11, 0), c);
    }
  }
  // Short enough for a third of a figure (about 60 characters).
  std::string text = "axis fitted to iterations from " + compact_number(std::ceil(r.later_from));
  if (last_clipped >= 0) text = "iterations 0\u2013" + std::to_string(last_clipped) + " clipped (arrowheads)";
  text += "; whole run " + compact_number(f.inverse(r.full_lo)) + " to " + compact_number(f.inverse(r.full_hi));
  font.draw(dl, {a.x, a.y - 6}, text, {.size = 13, .color = Color::rgb(0x606060), .align_y = 1.0f});
}

}  // namespace

CurvesData curves_from_runs(const std::vector<const RunData*>& runs, const std::vector<std::string>& columns) {
  CurvesData data;
  for (const auto& col : columns) {
    CurvesData::Metric m{col, metric_label(col), {}};
    for (const RunData* run : runs) {
      const int c = run->column(col), it = run->column("iteration");
      if (c < 0 || it < 0) continue;
      std::map<int, std::vector<double>> by_iteration;
      for (const auto& row : run->curve_rows) {
        by_iteration[static_cast<int>(row[static_cast<std::size_t>(it)])].push_back(row[static_cast<std::size_t>(c)]);
      }
      CurveSeries s;
      s.label = run->label();
      for (const auto& [i, values] : by_iteration) {
        double mean = 0, var = 0;
        for (double v : values) mean += v;
        mean /= static_cast<double>(values.size());
        for (double v : values) var += (v - mean) * (v - mean);
        s.iteration.push_back(i);
        s.mean.push_back(mean);
        s.std.push_back(std::sqrt(var / static_cast<double>(values.size())));
        s.trials = static_cast<int>(values.size());
      }
      m.runs.push_back(std::move(s));
    }
    data.metrics.push_back(std::move(m));
  }
  return data;
}

void CurvesView::draw(DrawList& dl, const CurvesData& data, const Rect& panel, const Font& font) {
  const std::size_t n = std::max<std::size_t>(1, data.metrics.size());
  float top = 0;
  if (!data.title.empty()) {
    dl.begin_overlay(panel);
    draw_title(dl, font, panel, data.title);
    top = 30;
  }
  const float w = panel.w / static_cast<float>(n);
  // One legend for all panels (the runs are the same in each), in the first panel's emptiest
  // corner, or in a row above the panels where it would not fit inside (a narrow window).
  std::vector<LegendEntry> legend;
  if (!data.metrics.empty()) {
    for (std::size_t r = 0; r < data.metrics[0].runs.size(); ++r) {
      const auto& run = data.metrics[0].runs[r];
      std::string label = run.label;
      if (run.trials > 1) label += " (" + std::to_string(run.trials) + " trials, mean \u00b1 std)";
      legend.push_back({LegendEntry::Kind::kLine, label, series_color(static_cast<int>(r))});
    }
  }
  PlotStyle first_style;
  first_style.margin_left = 86;
  first_style.margin_top = 40;
  const bool legend_inside =
      legend_fits(font, plot_area(Rect{panel.x, panel.y + top, w, panel.h - top}, first_style), legend);
  if (!legend.empty() && !legend_inside) {
    dl.begin_overlay(panel);
    draw_legend_row(dl, font, {panel.x + 12, panel.y + top + 12}, legend);
    top += 24;
  }
  for (std::size_t k = 0; k < data.metrics.size(); ++k) {
    const auto& m = data.metrics[k];
    const Rect sub{panel.x + w * static_cast<float>(k), panel.y + top, w, panel.h - top};
    double x0 = std::numeric_limits<double>::max(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const auto& s : m.runs) {
      for (std::size_t i = 0; i < s.iteration.size(); ++i) {
        x0 = std::min(x0, s.iteration[i]);
        x1 = std::max(x1, s.iteration[i]);
      }
    }
    if (x0 > x1) x0 = 0, x1 = 1;
    if (!(x1 > x0)) x1 = x0 + 1;
    const SymLog f = choose_scale(m);
    std::vector<Band> bands;
    for (const auto& s : m.runs) {
      Band band;
      band.iteration = s.iteration;
      for (std::size_t i = 0; i < s.iteration.size(); ++i) {
        band.lo.push_back(f(s.mean[i] - s.std[i]));
        band.mid.push_back(f(s.mean[i]));
        band.hi.push_back(f(s.mean[i] + s.std[i]));
      }
      bands.push_back(std::move(band));
    }
    // Too short a run to tell a start from an end, or a symlog axis: the whole of it.
    const YRange range = fit_y_range(bands, x1 - x0 >= 20 && f.c == 0 ? x0 + 0.2 * (x1 - x0) : x0);
    y0 = range.lo, y1 = range.hi;
    const double pad = 0.06 * (y1 - y0);
    PlotStyle style;
    style.margin_left = 86;
    style.margin_top = range.clipped() ? 40 : 24;
    const Camera2D cam = Camera2D::fit(plot_area(sub, style), {x0, y0 - pad}, {x1, y1 + pad}, false);
    AxesLabels labels{"iteration", m.label, ""};
    if (f.c > 0) {
      labels.y += ", symlog";
      labels.y_ticks = symlog_ticks(f, y0 - pad, y1 + pad, static_cast<int>(cam.viewport.h / 40));
    }

    dl.begin_overlay(sub);
    draw_grid(dl, cam, labels.y_ticks.empty() ? nullptr : &labels.y_ticks);
    dl.begin_layer(cam.transform(), cam.viewport);
    for (std::size_t r = 0; r < bands.size(); ++r) {
      const auto& s = bands[r];
      const Color c = series_color(static_cast<int>(r));
      for (std::size_t i = 1; i < s.iteration.size(); ++i) {
        const float xa = static_cast<float>(s.iteration[i - 1]), xb = static_cast<float>(s.iteration[i]);
        dl.quad({xa, static_cast<float>(s.lo[i - 1])}, {xb, static_cast<float>(s.lo[i])},
                {xb, static_cast<float>(s.hi[i])}, {xa, static_cast<float>(s.hi[i - 1])}, c.with_alpha(50));
      }
    }
    for (std::size_t r = 0; r < bands.size(); ++r) {
      const auto& s = bands[r];
      std::vector<Eigen::Vector2f> line;
      for (std::size_t i = 0; i < s.iteration.size(); ++i) {
        line.emplace_back(static_cast<float>(s.iteration[i]), static_cast<float>(s.mid[i]));
      }
      dl.polyline(line, series_color(static_cast<int>(r)), 2.2f);
    }
    if (data.marker_iteration >= 0) {
      const float x = static_cast<float>(data.marker_iteration);
      dl.line(Eigen::Vector2f(x, static_cast<float>(y0 - pad)), Eigen::Vector2f(x, static_cast<float>(y1 + pad)),
              Color::rgb(0x555555, 160), 1.5f);
    }
    dl.begin_overlay(sub);
    draw_axes(dl, font, cam, labels, style);
    if (range.clipped()) draw_clip_marks(dl, font, cam, bands, range, f);
    if (k == 0 && legend_inside) {
      // The corner whose box covers the fewest curve and band vertices.
      std::vector<Eigen::Vector2f> occupied;
      for (const auto& s : bands) {
        for (std::size_t i = 0; i < s.iteration.size(); ++i) {
          for (const double y : {s.lo[i], s.mid[i], s.hi[i]}) occupied.push_back(cam.to_pixel({s.iteration[i], y}));
        }
      }
      draw_legend(dl, font, cam.viewport, legend, emptiest_corner(font, cam.viewport, legend, occupied, {3, 1, 0, 2}));
    }
  }
}

}  // namespace es::ui
