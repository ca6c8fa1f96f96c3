#include "ui/scenes/reacher_pictures.hpp"

#include "ui/data/scenes.hpp"

namespace es::ui {

ReacherSceneData reacher_scene(const RunData& run, int trial, int iteration) {
  return run_scene<ReacherSceneData, ReacherTrace>(run, trial, iteration, "reacher", "final arm configurations");
}

namespace {

void draw_arms(DrawList& dl, const RunData& run, int trial, int iteration, const Rect& panel) {
  const ReacherSceneData d = reacher_scene(run, trial, iteration);
  ReacherView::draw(dl, d, ReacherView::default_camera(d, panel), panel);
}

std::vector<FigureFile> reacher_figures(const std::vector<const RunData*>& runs) {
  std::vector<FigureFile> out;
  out.push_back(curves_figure("fig1_curves", runs, "Fig. 1  Reacher: reward, policy entropy and outcome entropy"));
  FigureFile arms{"fig2_final_arms", {}, 0, 0};
  const auto panels =
      panel_figure(arms, runs.size(), "Fig. 2  Final arm configurations of all samples of the last iteration");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    ReacherSceneData d = reacher_scene(*runs[i], 0);
    d.title = runs[i]->label();
    ReacherView::draw(arms.draw_list, d, ReacherView::default_camera(d, panels[i]), panels[i]);
  }
  out.push_back(std::move(arms));
  out.push_back(
      outcomes_figure("fig3_outcomes", runs, "Fig. 3  Outcomes, feature centres and learned outcome density"));
  return out;
}

}  // namespace

void register_reacher_pictures(std::vector<TaskPictures>& entries) {
  entries.push_back({"reacher",
                     {{"reacher", "final arm configurations of every sample over the workspace", draw_arms}},
                     reacher_figures});
}

}  // namespace es::ui
