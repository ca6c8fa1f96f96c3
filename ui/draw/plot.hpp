#pragma once
// Axes for figures that read on their own: a frame around the data area, "nice" ticks with
// labels, axis labels with units, a title, a legend, a colour bar. Everything is drawn in frame
// pixels into the current (overlay) layer; the data area is a Camera2D's viewport.
#include <string>
#include <vector>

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

struct AxesLabels {
  std::string x, y, title;
  bool x_tick_labels = true;  // off when the caller labels categories itself
};
// Light grid lines at the ticks (draw before the data).
void draw_grid(DrawList& dl, const Camera2D& cam);
// Frame, ticks, tick labels, axis labels and title (draw after the data).
void draw_axes(DrawList& dl, const Font& font, const Camera2D& cam, const AxesLabels& labels,
               const PlotStyle& style = {});
void draw_title(DrawList& dl, const Font& font, const Rect& panel, const std::string& title,
                const PlotStyle& style = {});

struct LegendEntry {
  enum class Kind { kLine, kPoint, kBox } kind = Kind::kLine;
  std::string label;
  Color color;
  Color outline = colors::kTransparent;
};
// A boxed legend in the top-right (corner 1), top-left (0), bottom-left (2) or bottom-right (3)
// of `area`.
void draw_legend(DrawList& dl, const Font& font, const Rect& area, const std::vector<LegendEntry>& entries,
                 int corner = 1);
// A vertical colour bar with ticks for values lo..hi.
void draw_colorbar(DrawList& dl, const Font& font, const Rect& bar, double lo, double hi, const std::string& label,
                   Color (*map)(double));

}  // namespace es::ui
