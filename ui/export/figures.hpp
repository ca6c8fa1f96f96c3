#pragma once
// `empowered figures`: the paper's figure set for one or several run directories, one PNG each
// named after the figure. Each task's figures are its own (ui/scenes/): reacher runs give
// fig1_curves, fig2_final_arms, fig3_outcomes (one panel per run); table tennis runs fig5_curves,
// fig6_ball_paths, fig7_landing_points, fig8_outcomes.
#include <filesystem>
#include <vector>

#include "ui/data/run_data.hpp"
#include "ui/export/figure_layout.hpp"
#include "ui/export/offscreen_renderer.hpp"

namespace es::ui {

// Draw lists of every figure that the runs allow (no GL needed), in the order of the scene
// registry; InputError when no run is of a task with figures.
std::vector<FigureFile> build_figures(const std::vector<RunData>& runs);
// Renders and writes them into out_dir (created); returns the paths written.
std::vector<std::filesystem::path> write_figures(OffscreenRenderer& renderer, const std::vector<RunData>& runs,
                                                 const std::filesystem::path& out_dir);

}  // namespace es::ui
