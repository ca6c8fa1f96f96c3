// `empowered figures`: the paper's figure set for one or several run directories, and the
// trade-off of a sweep (fig_front.png).
#include <filesystem>
#include <iostream>
#include <optional>

#include "app/commands/commands.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "ui/data/run_data.hpp"
#include "ui/export/figures.hpp"
#include "ui/export/front_figure.hpp"
#include "ui/export/offscreen_renderer.hpp"
#include "ui/export/png.hpp"

namespace es::app {

void add_figures_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "figures", "Render the paper's figures (fig1_curves.png, ...) for run directories, fig_front.png for a sweep");
  auto runs = std::make_shared<std::vector<std::string>>();
  auto sweep = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--run", *runs, "run directory (repeat for several runs, e.g. REPS and Empowered)");
  cmd->add_option("--sweep", *sweep,
                  "sweep directory, merged (`sweep merge`): fig_front.png, reward against outcome "
                  "entropy and outcome area");
  cmd->add_option("--out", *out, "directory to write the PNG files into")->required();
  auto gl = std::make_shared<std::string>(ui::default_headless_backend());
  cmd->add_option("--gl", *gl, "headless OpenGL: auto (OSMesa, else EGL) | osmesa | egl (default: $ES_GL or auto)")
      ->check(CLI::IsMember({"auto", "osmesa", "egl"}));
  cmd->callback([runs, sweep, out, gl] {
    if (runs->empty() && sweep->empty()) throw InputError("figures needs --run DIR (one or more) or --sweep DIR");
    std::vector<ui::RunData> data;
    for (const auto& r : *runs) data.push_back(ui::load_run(r));
    std::optional<ui::FigureFile> front;
    if (!sweep->empty()) front = ui::front_figure(ui::load_front(*sweep));
    // The output directory is made (and found writable) before anything is rendered.
    std::error_code ec;
    std::filesystem::create_directories(*out, ec);
    if (ec || !std::filesystem::is_directory(*out)) {
      throw InputError("--out " + *out + " cannot be made a directory" + (ec ? ": " + ec.message() : std::string()));
    }
    check_writable_file(std::filesystem::path(*out) / "fig.png", "--out");
    ui::OffscreenRenderer renderer(ui::OffscreenRenderer::kPrintSamples, *gl);
    if (!data.empty()) {
      for (const auto& path : ui::write_figures(renderer, data, *out)) std::cout << "wrote " << path.string() << "\n";
    }
    if (front) {
      const auto path = std::filesystem::path(*out) / (front->name + ".png");
      ui::write_png(path, renderer.render(front->draw_list, front->width, front->height));
      std::cout << "wrote " << path.string() << "\n";
    }
  });
}

}  // namespace es::app
