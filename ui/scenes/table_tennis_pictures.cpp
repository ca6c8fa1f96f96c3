#include "ui/scenes/table_tennis_pictures.hpp"

#include "ui/data/scenes.hpp"
#include "ui/views/table_top_view.hpp"

namespace es::ui {

TableTennisSceneData table_tennis_scene(const RunData& run, int trial, int iteration) {
  return run_scene<TableTennisSceneData, TableTennisTrace>(run, trial, iteration, "table-tennis", "ball paths");
}

namespace {

void draw_ball_paths(DrawList& dl, const RunData& run, int trial, int iteration, const Rect& panel) {
  const TableTennisSceneData d = table_tennis_scene(run, trial, iteration);
  TableTennisView::draw(dl, d, TableTennisView::default_camera(panel), panel);
}

void draw_table_top(DrawList& dl, const RunData& run, int trial, int iteration, const Rect& panel) {
  TableTennisSceneData d = table_tennis_scene(run, trial, iteration);
  d.title = run_scene_title(run, trial, iteration, "landing points");
  TableTopView::draw(dl, d, TableTopView::default_camera(d, panel), panel);
}

std::vector<FigureFile> table_tennis_figures(const std::vector<const RunData*>& runs) {
  std::vector<FigureFile> out;
  out.push_back(curves_figure("fig5_curves", runs, "Fig. 5  Table tennis: reward, policy entropy and outcome entropy"));
  FigureFile paths{"fig6_ball_paths", {}, 0, 0}, top_view{"fig7_landing_points", {}, 0, 0};
  const auto p6 = panel_figure(paths, runs.size(), "Fig. 6  Ball paths of all samples of the last iteration");
  const auto p7 = panel_figure(top_view, runs.size(), "Fig. 7  Landing points on the table (top view)");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    TableTennisSceneData d = table_tennis_scene(*runs[i], 0);
    d.title = runs[i]->label();
    TableTennisView::draw(paths.draw_list, d, TableTennisView::default_camera(p6[i]), p6[i]);
    TableTopView::draw(top_view.draw_list, d, TableTopView::default_camera(d, p7[i]), p7[i]);
  }
  out.push_back(std::move(paths));
  out.push_back(std::move(top_view));
  out.push_back(outcomes_figure("fig8_outcomes", runs, "Fig. 8  Outcome distribution"));
  return out;
}

}  // namespace

void register_table_tennis_pictures(std::vector<TaskPictures>& entries) {
  entries.push_back({"table-tennis",
                     {{"table-tennis", "the robot and every sample's ball path in 3-D", draw_ball_paths},
                      {"table-top", "the table from above with every sample's landing point", draw_table_top}},
                     table_tennis_figures});
}

}  // namespace es::ui
