#pragma once
// The real window: GLFW + Dear ImGui's GLFW and OpenGL3 backends, running App until the window
// closes (or a test hook says so). Test hooks make it scriptable under Xvfb.
#include <filesystem>
#include <string>

#include "ui/studio/app.hpp"

namespace es::studio {

struct WindowOptions {
  AppOptions app;
  int width = 1280, height = 720;
  bool vsync = true;
  std::filesystem::path config_dir;  // for imgui.ini; empty: the user's config dir
  // Test hooks
  std::filesystem::path screenshot;  // whole window, written at the last frame (or on quit)
  int quit_after_frames = -1;        // -1: run until closed
  bool report_frame_times = false;   // median and 95th percentile on exit (stdout)
  int warmup_frames = 30;            // not counted in the report
};

// Returns the process exit status (0 on a clean close; 1 if no window could be opened).
int run_window(WindowOptions options);

}  // namespace es::studio
