#include "ui/scenes/puck_pictures.hpp"

#include "ui/data/scenes.hpp"

namespace es::ui {

PuckSceneData puck_scene(const RunData& run, int trial, int iteration) {
  return run_scene<PuckSceneData, PuckTrace>(run, trial, iteration, "puck", "puck paths");
}

namespace {

void draw_table(DrawList& dl, const RunData& run, int trial, int iteration, const Rect& panel) {
  const PuckSceneData d = puck_scene(run, trial, iteration);
  PuckView::draw(dl, d, PuckView::default_camera(d, panel), panel);
}

std::vector<FigureFile> puck_figures(const std::vector<const RunData*>& runs) {
  std::vector<FigureFile> out;
  out.push_back(curves_figure("fig9_curves", runs, "Fig. 9  Puck: reward, policy entropy and outcome entropy"));
  FigureFile paths{"fig10_puck_paths", {}, 0, 0};
  const auto panels = panel_figure(paths, runs.size(), "Fig. 10  Puck paths of all samples of the last iteration");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    PuckSceneData d = puck_scene(*runs[i], 0);
    d.title = runs[i]->label();
    PuckView::draw(paths.draw_list, d, PuckView::default_camera(d, panels[i]), panels[i]);
  }
  out.push_back(std::move(paths));
  out.push_back(outcomes_figure("fig11_outcomes", runs, "Fig. 11  Outcomes, feature centres and learned density"));
  return out;
}

}  // namespace

void register_puck_pictures(std::vector<TaskPictures>& entries) {
  entries.push_back({"puck",
                     {{"puck", "the table from above: every sample's puck path and resting place", draw_table}},
                     puck_figures});
}

}  // namespace es::ui
