#include "ui/export/figure_layout.hpp"

#include <algorithm>

#include "ui/data/scenes.hpp"
#include "ui/draw/font.hpp"
#include "ui/views/curves_view.hpp"
#include "ui/views/outcome_view.hpp"

namespace es::ui {

namespace {
constexpr float kPanelW = 720, kPanelH = 620, kTitleH = 44;
}  // namespace

std::vector<Rect> panel_figure(FigureFile& f, std::size_t n, const std::string& title) {
  const std::size_t cols = std::min<std::size_t>(std::max<std::size_t>(n, 1), 3);
  const std::size_t rows = (n + cols - 1) / cols;
  f.width = static_cast<int>(kPanelW * static_cast<float>(cols));
  f.height = static_cast<int>(kPanelH * static_cast<float>(rows) + kTitleH);
  f.draw_list.begin_overlay(Rect{0, 0, static_cast<float>(f.width), 40});
  default_font().draw(f.draw_list, {f.width * 0.5f, 10}, title, {.size = 22, .align_x = 0.5f});
  std::vector<Rect> r;
  for (std::size_t i = 0; i < n; ++i) {
    r.push_back(
        {kPanelW * static_cast<float>(i % cols), kTitleH + kPanelH * static_cast<float>(i / cols), kPanelW, kPanelH});
  }
  return r;
}

FigureFile curves_figure(const std::string& name, const std::vector<const RunData*>& runs, const std::string& title) {
  FigureFile f{name, {}, 1800, 560};
  CurvesData d = curves_from_runs(runs);
  d.title = title;
  CurvesView::draw(f.draw_list, d, Rect{0, 0, 1800, 560});
  return f;
}

FigureFile outcomes_figure(const std::string& name, const std::vector<const RunData*>& runs, const std::string& title) {
  FigureFile f{name, {}, 0, 0};
  const auto panels = panel_figure(f, runs.size(), title);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    OutcomeViewData o = outcome_data(*runs[i], 0);
    o.title = runs[i]->label();
    OutcomeView::draw(f.draw_list, o, OutcomeView::default_camera(o, panels[i]), panels[i]);
  }
  return f;
}

}  // namespace es::ui
