// `empowered gui` (and `empowered` with no arguments): the interactive app in a GLFW window.
#include <algorithm>
#include <memory>
#include <thread>
#include <tuple>

#include "app/commands/commands.hpp"
#include "app/commands/config_flags.hpp"
#include "app/commands/flag_values.hpp"
#include "engine/core/error.hpp"
#include "engine/core/limits.hpp"
#include "ui/export/view_export.hpp"
#include "ui/studio/glfw_window.hpp"

namespace es::app {

namespace {
struct GuiFlags {
  ConfigFlags config;
  std::string size = "1280x720";
  std::string screenshot, config_dir, output_dir = "out/app", session;
  int quit_after_frames = -1;
  std::string rate_cap = "0";
  bool paused = false, no_vsync = false, frame_times = false, full_redraw = false;
  bool swap_buffers = false;
};

int run_gui(const GuiFlags& f) {
  studio::WindowOptions o;
  // Every flag is checked before the window opens: an X error on a 100000-pixel window is no
  // message.
  std::tie(o.width, o.height) = ui::parse_size(f.size, limits::kMinWindowWidth, limits::kMinWindowHeight);
  o.app.config = f.config.resolve();
  // Leave a core to the window: a learner using every core makes frames stutter.
  if (!f.config.threads) {
    o.app.config.threads =
        std::clamp(static_cast<int>(std::thread::hardware_concurrency()) - 1, 1, limits::kMaxThreads);
  }
  o.app.start_paused = f.paused;
  o.app.session = f.session;
  o.app.settings.output_dir = f.output_dir;
  o.app.settings.rate_cap = static_cast<float>(number_flag("--rate-cap", f.rate_cap, 0.0, 1e6));
  o.screenshot = f.screenshot;
  o.config_dir = f.config_dir;
  o.quit_after_frames = f.quit_after_frames;
  o.vsync = !f.no_vsync;
  o.full_redraw = f.full_redraw;
  o.swap_buffers = f.swap_buffers;
  o.report_frame_times = f.frame_times;
  return studio::run_window(std::move(o));
}
}  // namespace

void add_gui_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("gui", "Open the interactive app (also: `empowered` with no arguments)");
  auto f = std::make_shared<GuiFlags>();
  f->config.add_to(*cmd);
  cmd->add_option("--size", f->size, "window size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_flag("--paused", f->paused, "start with learning paused");
  cmd->add_option("--rate-cap", f->rate_cap, "at most this many iterations per second (0: as fast as possible)");
  cmd->add_option("--session", f->session,
                  "open this saved session at start (checked like the Load button: a broken file is reported in the "
                  "log and the app starts without it)");
  cmd->add_option("--output-dir", f->output_dir, "where screenshots go")->capture_default_str();
  cmd->add_option("--config-dir", f->config_dir,
                  "where imgui.ini (the layout) lives; default $XDG_CONFIG_HOME/empowered-skills");
  // Test hooks (end-to-end test, benchmark)
  cmd->add_option("--screenshot", f->screenshot, "write the whole window to this PNG at the last frame");
  cmd->add_option("--quit-after-frames", f->quit_after_frames, "close after this many frames");
  cmd->add_flag("--no-vsync", f->no_vsync, "do not wait for the display (frame-time benchmark)");
  cmd->add_flag("--full-redraw", f->full_redraw,
                "draw every frame whole, not only where it changed (frame-time benchmark's reference)");
  cmd->add_flag("--swap-buffers", f->swap_buffers,
                "present each frame by a buffer swap, not by copying what changed to the screen (frame-time "
                "benchmark's reference)");
  cmd->add_flag("--frame-times", f->frame_times, "print median and 95th percentile frame time on exit");
  cmd->callback([f] {
    const int status = run_gui(*f);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

int run_default_gui() {
  GuiFlags f;
  return run_gui(f);
}

}  // namespace es::app
