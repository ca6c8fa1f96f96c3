#pragma once
// The building blocks of a task's figure set (ui/scenes/): a figure file, a row-major grid of
// one panel per run under a title, and the figures every task has in the same shape (learning
// curves, outcome views).
#include <string>
#include <vector>

#include "ui/data/run_data.hpp"
#include "ui/draw/draw_list.hpp"

namespace es::ui {

struct FigureFile {
  std::string name;  // e.g. "fig2_final_arms"
  DrawList draw_list;
  int width = 0, height = 0;
};

// Sizes `figure` for `n` panels side by side (at most three per row) under `title`, draws the
// title and returns the panels' rectangles.
std::vector<Rect> panel_figure(FigureFile& figure, std::size_t n, const std::string& title);
// Reward, policy entropy and outcome entropy of the runs, one series each.
FigureFile curves_figure(const std::string& name, const std::vector<const RunData*>& runs, const std::string& title);
// One outcome view per run (its last iteration): outcomes, feature centres, learned density.
FigureFile outcomes_figure(const std::string& name, const std::vector<const RunData*>& runs, const std::string& title);

}  // namespace es::ui
