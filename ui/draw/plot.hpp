#pragma once
// Axes for figures that read on their own: a frame around the data area, "nice" ticks with
// labels, axis labels with units, a title, a legend, a colour bar. Everything is drawn in frame
// pixels into the current (overlay) layer; the data area is a Camera2D's viewport.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "engine/outcomes/outcome_grid.hpp"
#include "ui/draw/camera.hpp"
#include "ui/draw/draw_list.hpp"
#include "ui/draw/font.hpp"

namespace es::ui {

struct PlotStyle {
  float margin_left = 78, margin_right = 22, margin_top = 44, margin_bottom = 58;
  float tick_text = 14, label_text = 16, title_text = 20;
};

// The data area of a panel after leaving room for labels and title.
Rect plot_area(const Rect& panel, const PlotStyle& style = {});
// Tick positions at 1, 2 or 5 times a power of ten covering [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
std::string tick_label(double value, double step);
// 1e-05 as "1e−5", 3.2e-3 as "3.2e−3" (one significant digit more when the mantissa is not whole;
// a typographic minus): log-axis ticks and small quantities in figures.
std::string scientific_label(double value);

struct AxesLabels {
  std::string x, y, title;
  bool x_tick_labels = true;  // off when the caller labels categories itself
  bool x_log10 = false;       // x values are log10 of the data: ticks labelled 1e−8, 1e−7, ...
  // The y ticks (axis units) and their labels, for a scale of the caller's (symlog); empty: nice_ticks.
  std::vector<std::pair<double, std::string>> y_ticks = {};
};
// Light grid lines at the ticks (draw before the data).
void draw_grid(DrawList& dl, const Camera2D& cam, const std::vector<std::pair<double, std::string>>* y_ticks = nullptr);
// Frame, ticks, tick labels, axis labels and title (draw after the data).
void draw_axes(DrawList& dl, const Font& font, const Camera2D& cam, const AxesLabels& labels,
               const PlotStyle& style = {});
void draw_title(DrawList& dl, const Font& font, const Rect& panel, const std::string& title,
                const PlotStyle& style = {});

// Marker shapes for scatter plots, drawn in frame pixels (filled, or hollow: the outline only).
// kCross: an x of two strokes (feature centres); kTick: a vertical stroke (centres on an axis).
enum class Marker { kCircle, kSquare, kTriangle, kDiamond, kCross, kTick };
void draw_marker(DrawList& dl, const Eigen::Vector2f& center, Marker marker, float size, Color color,
                 bool hollow = false, Color outline = colors::kBlack);

struct LegendEntry {
  // kMarker: the shape of draw_marker (filled or hollow), so that a legend shows what the plot
  // draws; kPoint: the renderer's round points (DrawList::point).
  enum class Kind { kLine, kPoint, kBox, kMarker } kind = Kind::kLine;
  std::string label;
  Color color;
  Color outline = colors::kTransparent;
  Marker marker = Marker::kCircle;
  bool hollow = false;
  bool line_too = false;  // kMarker on a line (a joined series)
};
// The box draw_legend draws in the top-right (corner 1), top-left (0), bottom-left (2) or
// bottom-right (3) of `area`.
Rect legend_rect(const Font& font, const Rect& area, const std::vector<LegendEntry>& entries, int corner);
// The corner whose legend box covers the fewest of `occupied` (frame pixels of the data: points,
// curve vertices), ties to the earlier corner of `preference`.
int emptiest_corner(const Font& font, const Rect& area, const std::vector<LegendEntry>& entries,
                    const std::vector<Eigen::Vector2f>& occupied, const std::vector<int>& preference = {1, 0, 3, 2});
// Whether the legend's box fits inside `area` with room to spare (else draw_legend_row above it).
bool legend_fits(const Font& font, const Rect& area, const std::vector<LegendEntry>& entries);
// The entries in one row starting at `at` (left, vertical centre), for a strip outside the axes.
void draw_legend_row(DrawList& dl, const Font& font, const Eigen::Vector2f& at,
                     const std::vector<LegendEntry>& entries);
// A boxed legend in a corner of `area` (see legend_rect).
void draw_legend(DrawList& dl, const Font& font, const Rect& area, const std::vector<LegendEntry>& entries,
                 int corner = 1);
// The cells of a 2-D midpoint grid (engine/outcomes/outcome_grid.hpp), into the current 2-D
// layer: cell k (row k of grid.points) filled with color(k), skipped where that is transparent.
void draw_grid_cells(DrawList& dl, const OutcomeGrid& grid, const std::function<Color(Eigen::Index)>& color);
// A vertical colour bar with ticks for values lo..hi; with `log10_ticks` lo..hi are decades and
// each whole one is labelled with its value (0.001, 0.01, 0.1, 1).
void draw_colorbar(DrawList& dl, const Font& font, const Rect& bar, double lo, double hi, const std::string& label,
                   Color (*map)(double), bool log10_ticks = false);

}  // namespace es::ui
