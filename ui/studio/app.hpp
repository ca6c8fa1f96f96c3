#pragma once
// The app, independent of the platform: give it a current GL 3.3 context and an ImGui context,
// call frame() between ImGui::NewFrame() and ImGui::Render() once per displayed frame, and draw
// ImGui's draw data. The GLFW window (glfw_window.cpp) and the headless UI tests do exactly
// that, so tests exercise the window's own code.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "engine/learning/experiment_config.hpp"
#include "ui/studio/app_settings.hpp"
#include "ui/studio/picture_thread.hpp"

namespace es::studio {

struct AppState;
struct WidgetRect;
class LearnerSet;

struct AppOptions {
  ExperimentConfig config;
  bool start_paused = false;
  AppSettings settings;
  // A session file to open at start (gui --session), as the Load button would: a broken one is
  // reported in the log and the app keeps the learner built from `config`.
  std::string session;
  // Makes a GL context current on the picture thread (the window gives a hidden one); empty:
  // pictures are drawn on the UI thread, in its context (headless tests).
  PictureThread::ContextFactory picture_context;
};

// Style and fonts for the ImGui context (call once after CreateContext, before the first frame).
void setup_imgui_style(float font_size = 15.0f);

class App {
 public:
  explicit App(AppOptions options);
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  // Builds this frame's windows and redraws the panel pictures that changed. Never waits for
  // the learners: it shows the latest snapshot of each.
  void frame();
  // The platform calls it after each buffer swap: wakes the picture thread for the pictures and
  // releases the frame queued (PictureThread::wake).
  void after_swap();

  LearnerSet& learners();
  AppSettings& settings();
  AppState& state();
  // Where the named widget was drawn last frame (tests and scripted input).
  std::optional<WidgetRect> widget(const std::string& name) const;

  // Whole-window screenshot wanted this frame (button, F12, --screenshot): the platform reads
  // back its framebuffer after drawing and calls screenshot_done.
  std::optional<std::filesystem::path> take_window_screenshot_request();
  void request_window_screenshot(const std::filesystem::path& path = {});
  void screenshot_done(const std::filesystem::path& path, const std::string& error);
  void request_quit();
  bool quit_requested() const;
  void set_frame_time(double ms);
  // No input for a while (the window's frame pacing says so): views that change once per
  // iteration redraw less often (AppState::idle_redraw_interval).
  void set_idle(bool idle);

 private:
  std::unique_ptr<AppState> st_;
};

}  // namespace es::studio
