// `empowered export`: one view of a run directory as a PNG, or as one PNG per kept iteration
// (`--frames`), rendered headless (OSMesa).
#include <iostream>

#include "app/commands/commands.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "ui/data/run_data.hpp"
#include "ui/export/offscreen_renderer.hpp"
#include "ui/export/view_export.hpp"
#include "ui/scenes/scene_registry.hpp"

namespace es::app {

void add_export_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "Render one view of a run directory to a PNG file (no display needed)");
  struct Options {
    std::string run, view, size = "1280x720", out;
    int iteration = -1, trial = 0, msaa = 1;
    bool frames = false;
    std::string gl = ui::default_headless_backend();
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--gl", o->gl, "headless OpenGL: auto (OSMesa, else EGL) | osmesa | egl (default: $ES_GL or auto)")
      ->check(CLI::IsMember({"auto", "osmesa", "egl"}));
  cmd->add_option("--run", o->run, "run directory written by `empowered run`")->required();
  cmd->add_option("--view", o->view, ui::view_names() + " (default: the run's task's first view)");
  cmd->add_option("--iteration", o->iteration,
                  "iteration to show: the last (default) or one `run --keep-last/--record-every` kept");
  cmd->add_option("--trial", o->trial, "trial whose samples to show")->capture_default_str();
  cmd->add_option("--size", o->size, "WIDTHxHEIGHT in pixels")->capture_default_str();
  cmd->add_option("--msaa", o->msaa,
                  "samples per pixel for 3-D views (their mesh edges; lines and text are antialiased anyway)")
      ->check(CLI::IsMember({1, 2, 4, 8}))
      ->capture_default_str();
  cmd->add_flag("--frames", o->frames,
                "one PNG per kept iteration: --out is a directory of frame_00000.png ... and frames.csv");
  cmd->add_option("--out", o->out, "PNG file to write (atomically); with --frames, the directory (written whole)")
      ->required();
  cmd->callback([o] {
    // Validate the cheap inputs before creating a GL context.
    ui::ExportRequest r;
    if (!o->view.empty()) r.view = ui::parse_view(o->view);
    std::tie(r.width, r.height) = ui::parse_size(o->size);
    r.trial = o->trial;
    r.iteration = o->iteration;
    if (o->frames) {
      if (o->iteration != -1) throw InputError("--frames draws every kept iteration; leave out --iteration");
      check_replaceable_directory(o->out, ui::is_frame_file, "--out");
    } else {
      check_writable_file(o->out, "--out");
    }
    const ui::RunData run = ui::load_run(o->run);
    if (o->view.empty()) r.view = o->view = ui::default_view(run.task);
    ui::OffscreenRenderer renderer(o->msaa, o->gl);
    if (o->frames) {
      const std::vector<int> drawn = ui::export_frames(renderer, run, r, o->out);
      std::cout << "wrote " << drawn.size() << " frames of " << o->view << " (iterations " << drawn.front() << ".."
                << drawn.back() << ") to " << o->out << "\n"
                << "video: ffmpeg -framerate 10 -i " << o->out << "/frame_%05d.png -c:v libx264 -pix_fmt yuv420p "
                << o->view << ".mp4\n";
      return;
    }
    ui::export_view(renderer, run, r, o->out);
    std::cout << "wrote " << o->out << " (" << r.width << "x" << r.height << ", " << o->view << ")\n";
  });
}

}  // namespace es::app
