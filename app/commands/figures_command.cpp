// `empowered figures`: the paper's figure set for one or several run directories.
#include <iostream>

#include "app/commands/commands.hpp"
#include "ui/data/run_data.hpp"
#include "ui/export/figures.hpp"
#include "ui/export/offscreen_renderer.hpp"

namespace es::app {

void add_figures_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("figures", "Render the paper's figures (fig1_curves.png, ...) for run directories");
  auto runs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--run", *runs, "run directory (repeat for several runs, e.g. REPS and Empowered)")->required();
  cmd->add_option("--out", *out, "directory to write the PNG files into")->required();
  cmd->callback([runs, out] {
    std::vector<ui::RunData> data;
    for (const auto& r : *runs) data.push_back(ui::load_run(r));
    ui::OffscreenRenderer renderer;
    for (const auto& path : ui::write_figures(renderer, data, *out)) std::cout << "wrote " << path.string() << "\n";
  });
}

}  // namespace es::app
