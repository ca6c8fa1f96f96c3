#include "ui/views/curves_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "ui/draw/plot.hpp"

namespace es::ui {
namespace {

std::string metric_label(const std::string& column) {
  if (column == "reward_mean") return "average reward";
  if (column == "policy_entropy") return "policy entropy [nats]";
  if (column == "outcome_entropy") return "outcome entropy [nats]";
  if (column == "outcome_entropy_knn") return "outcome entropy, k-NN [nats]";
  if (column == "outcome_area") return "outcome area";
  return column;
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
  for (std::size_t k = 0; k < data.metrics.size(); ++k) {
    const auto& m = data.metrics[k];
    const Rect sub{panel.x + w * static_cast<float>(k), panel.y + top, w, panel.h - top};
    double x0 = std::numeric_limits<double>::max(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const auto& s : m.runs) {
      for (std::size_t i = 0; i < s.iteration.size(); ++i) {
        x0 = std::min(x0, s.iteration[i]);
        x1 = std::max(x1, s.iteration[i]);
        y0 = std::min(y0, s.mean[i] - s.std[i]);
        y1 = std::max(y1, s.mean[i] + s.std[i]);
      }
    }
    if (x0 > x1) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
    if (!(x1 > x0)) x1 = x0 + 1;
    if (!(y1 > y0)) y0 -= 0.5, y1 += 0.5;
    const double pad = 0.06 * (y1 - y0);
    PlotStyle style;
    style.margin_left = 86;
    style.margin_top = 24;
    const Camera2D cam = Camera2D::fit(plot_area(sub, style), {x0, y0 - pad}, {x1, y1 + pad}, false);

    dl.begin_overlay(sub);
    draw_grid(dl, cam);
    dl.begin_layer(cam.transform(), cam.viewport);
    for (std::size_t r = 0; r < m.runs.size(); ++r) {
      const auto& s = m.runs[r];
      const Color c = series_color(static_cast<int>(r));
      for (std::size_t i = 1; i < s.iteration.size(); ++i) {
        const float xa = static_cast<float>(s.iteration[i - 1]), xb = static_cast<float>(s.iteration[i]);
        dl.quad({xa, static_cast<float>(s.mean[i - 1] - s.std[i - 1])}, {xb, static_cast<float>(s.mean[i] - s.std[i])},
                {xb, static_cast<float>(s.mean[i] + s.std[i])}, {xa, static_cast<float>(s.mean[i - 1] + s.std[i - 1])},
                c.with_alpha(50));
      }
    }
    for (std::size_t r = 0; r < m.runs.size(); ++r) {
      const auto& s = m.runs[r];
      std::vector<Eigen::Vector2f> line;
      for (std::size_t i = 0; i < s.iteration.size(); ++i) {
        line.emplace_back(static_cast<float>(s.iteration[i]), static_cast<float>(s.mean[i]));
      }
      dl.polyline(line, series_color(static_cast<int>(r)), 2.2f);
    }
    if (data.marker_iteration >= 0) {
      const float x = static_cast<float>(data.marker_iteration);
      dl.line(Eigen::Vector2f(x, static_cast<float>(y0 - pad)), Eigen::Vector2f(x, static_cast<float>(y1 + pad)),
              Color::rgb(0x555555, 160), 1.5f);
    }
    dl.begin_overlay(sub);
    draw_axes(dl, font, cam, {"iteration", m.label, ""}, style);
    if (k == 0) {
      std::vector<LegendEntry> legend;
      for (std::size_t r = 0; r < m.runs.size(); ++r) {
        std::string label = m.runs[r].label;
        if (m.runs[r].trials > 1) label += " (" + std::to_string(m.runs[r].trials) + " trials, mean \u00b1 std)";
        legend.push_back({LegendEntry::Kind::kLine, label, series_color(static_cast<int>(r))});
      }
      draw_legend(dl, font, cam.viewport, legend, 3);
    }
  }
}

}  // namespace es::ui
