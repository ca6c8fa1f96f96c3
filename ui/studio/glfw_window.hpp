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
  // Frame pacing (with vsync; ui/studio/frame_pacer.hpp): the loop waits out the rest of the
  // frame's period after each swap, woken early by input. A display that does not pace swaps
  // (Xvfb, some drivers) would otherwise be drawn as fast as the CPU allows, and under llvmpipe
  // a 1280x720 frame costs about 15 ms of CPU: frames nobody needs, taken from the learner. For
  // a second after any input the window draws at max_fps; otherwise at idle_fps, enough to watch
  // learning. With the table tennis learner on one core of two, measured: 10 idle frames per
  // second keep 0.89x of the headless learner's iterations per second, 15 keep 0.84x, 20 only
  // 0.62x.
  int max_fps = 60, idle_fps = 10;
  // Every frame drawn whole rather than only where it changed (retained_frame.hpp): the
  // reference the frame-time benchmark compares with.
  bool full_redraw = false;
  // Presented by a buffer swap, the frame kept in a framebuffer of its own and copied whole into
  // the back buffer first, even where only the changed rectangles could be copied to the screen
  // (ui/studio/glfw_sub_buffer.hpp): the benchmark's reference for that. --full-redraw implies it.
  bool swap_buffers = false;
  std::filesystem::path config_dir;  // for imgui.ini; empty: the user's config dir
  // Test hooks
  std::filesystem::path screenshot;  // whole window, written at the last frame (or on quit)
  int quit_after_frames = -1;        // -1: run until closed
  bool report_frame_times = false;   // median and 95th percentile on exit (stdout), learner rate
  int warmup_frames = 30;            // not counted in the report
};

// Returns the process exit status (0 on a clean close; 1 if no window could be opened).
int run_window(WindowOptions options);

}  // namespace es::studio
