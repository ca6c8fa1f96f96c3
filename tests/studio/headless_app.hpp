#pragma once
// The app under OSMesa with scripted input: the same App::frame() as the window, ImGui's
// OpenGL3 backend drawing through the window's RetainedFrame into a FrameTarget instead of a
// window, and mouse input set on ImGuiIO directly (1.86 has no event queue yet). A fixed time
// step makes frames reproducible.
#include <imgui.h>

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "ui/gl/frame_target.hpp"
#include "ui/headless/headless_context.hpp"
#include "ui/studio/app.hpp"
#include "ui/studio/app_state.hpp"
#include "ui/studio/picture_thread.hpp"
#include "ui/studio/retained_frame.hpp"

namespace es::studio::testing {

// A picture thread's context for AppOptions::picture_context: a headless one of its own, as the
// window's is an EGL surfaceless one.
PictureThread::ContextFactory headless_picture_context();

class HeadlessApp {
 public:
  explicit HeadlessApp(AppOptions options, int width = 1280, int height = 720);
  ~HeadlessApp();

  void frame(int n = 1);
  App& app() { return *app_; }
  AppState& state() { return app_->state(); }
  const ui::GlInfo& gl_info() const { return context_->info(); }
  // Centre of a widget remembered last frame (fails the test if it is missing).
  ImVec2 at(const std::string& widget) const;
  ImVec2 left_of(const std::string& widget, float inset = 3.0f) const;

  void move(ImVec2 p);
  void click(ImVec2 p);  // move, press, release over three frames
  void drag(ImVec2 from, ImVec2 to, int steps = 8);
  ui::Image screenshot();  // the whole window after one more frame
  // The window as the last frame left it; and the same frame drawn whole (no damage tracking),
  // the reference a frame kept between frames must equal (call both right after frame()).
  ui::Image pixels() const { return window_->read_pixels(); }
  ui::Image whole_redraw();
  double last_share() const { return retained_->last_share(); }  // of the pixels redrawn
  double last_covered_share() const { return retained_->last_covered_share(); }
  double last_copied_share() const { return retained_->last_copied_share(); }
  // Called in each frame after the app's panels, before ImGui renders: what a test draws over them.
  void set_overlay(std::function<void()> overlay) { overlay_ = std::move(overlay); }
  // Runs frames until no picture is being built in the background for a while (goldens).
  void settle();

  // Polls `pred` on the active learner's snapshot (frames keep running) for up to `seconds`.
  template <class P>
  bool wait_for(P pred, double seconds = 20.0);

 private:
  std::unique_ptr<ui::HeadlessContext> context_;
  ImGuiContext* imgui_ = nullptr;
  std::unique_ptr<ui::FrameTarget> window_, whole_;
  std::unique_ptr<RetainedFrame> retained_;  // draws the frames into window_, as the window does
  std::unique_ptr<App> app_;
  std::function<void()> overlay_;
  int width_, height_;
};

template <class P>
bool HeadlessApp::wait_for(P pred, double seconds) {
  const int polls = static_cast<int>(seconds * 100);
  for (int i = 0; i < polls; ++i) {
    if (pred(*app_->state().learners.active_snapshot())) return true;
    frame();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return pred(*app_->state().learners.active_snapshot());
}

// Runs frames (2 ms apart, for the workers) until `pred()` holds or `frames` have run; returns pred().
template <class P>
bool frames_until(HeadlessApp& h, P pred, int frames = 4000) {
  for (int i = 0; i < frames && !pred(); ++i) {
    h.frame();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return pred();
}

// The whole window against tests/studio/golden/NAME.png: 12 frames so the pictures are redrawn for
// the final snapshots, then until no background build is left (the replay step is off in
// goldens), with the renderer goldens' tolerance (tests/golden/README.md: 5/255, 0.1 % of the
// pixels); the app's frames are as deterministic as the views' when learners are paused at fixed
// iterations.
void expect_app_golden(HeadlessApp& h, const std::string& name);

// A small, quick configuration for tests: the reacher with few samples.
AppOptions test_options(const std::string& task = "reacher", int samples = 20);

}  // namespace es::studio::testing
