#include "tests/studio/headless_app.hpp"

#include <gtest/gtest.h>
#include <imgui_impl_opengl3.h>

#include "tests/ui/golden.hpp"
#include "ui/gl/gl.hpp"
#include "ui/studio/font_sampling.hpp"

namespace es::studio::testing {

void expect_app_golden(HeadlessApp& h, const std::string& name) {
  h.frame(12);
  h.settle();
  const ui::Image img = h.screenshot();
  if (ui::testing::updating_goldens()) ui::testing::record_renderer(h.gl_info().renderer, h.gl_info().version);
  const std::string msg = ui::testing::check_golden(name, img);
  EXPECT_TRUE(msg.empty()) << msg;
}

PictureThread::ContextFactory headless_picture_context() {
  struct Context : PictureContext {
    std::unique_ptr<ui::HeadlessContext> context = ui::make_headless_context();
  };
  return [] { return std::make_unique<Context>(); };
}

AppOptions test_options(const std::string& task, int samples) {
  AppOptions o;
  o.config = ExperimentConfig::for_task(task);
  o.config.samples = samples;
  o.config.threads = 2;
  o.config.seed = 7;
  o.config.update.beta = 0.0;
  o.start_paused = true;  // tests step the learners themselves: fixed states for goldens
  o.settings.show_frame_stats = false;
  o.settings.replay = false;  // the replayed step would depend on how many frames a test ran
  o.settings.output_dir = std::string(ES_TEST_OUTPUT_DIR) + "/app";
  return o;
}

HeadlessApp::HeadlessApp(AppOptions options, int width, int height) : width_(width), height_(height) {
  context_ = ui::make_headless_context();
  imgui_ = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the default layout, never a user's
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = 1.0f / 60.0f;
  setup_imgui_style();
  ImGui_ImplOpenGL3_Init("#version 330 core");
  window_ = std::make_unique<ui::FrameTarget>(width, height, 1, ui::Depth::colour_only);  // as the window's
  retained_ = std::make_unique<RetainedFrame>();
  app_ = std::make_unique<App>(std::move(options));
}

HeadlessApp::~HeadlessApp() {
  app_.reset();  // learners and GL objects before the contexts
  retained_.reset();
  whole_.reset();
  window_.reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(imgui_);
}

void HeadlessApp::frame(int n) {
  for (int i = 0; i < n; ++i) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
    io.DeltaTime = 1.0f / 60.0f;
    ImGui_ImplOpenGL3_NewFrame();
    sample_font_for_this_frame();
    ImGui::NewFrame();
    app_->frame();
    if (overlay_) overlay_();
    ImGui::Render();
    retained_->draw(*ImGui::GetDrawData(), kWindowBackground);
    retained_->present(window_->framebuffer());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    app_->after_swap();  // wakes a picture thread, if the options gave one
  }
}

ImVec2 HeadlessApp::at(const std::string& widget) const {
  const auto r = app_->widget(widget);
  EXPECT_TRUE(r.has_value()) << "no widget '" << widget << "' was drawn";
  return r ? r->center() : ImVec2(-1, -1);
}

ImVec2 HeadlessApp::left_of(const std::string& widget, float inset) const {
  const auto r = app_->widget(widget);
  EXPECT_TRUE(r.has_value()) << "no widget '" << widget << "' was drawn";
  return r ? ImVec2(r->min.x + inset, r->center().y) : ImVec2(-1, -1);
}

void HeadlessApp::move(ImVec2 p) {
  ImGui::GetIO().MousePos = p;
  frame();
}

void HeadlessApp::click(ImVec2 p) {
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = p;
  frame();
  io.MouseDown[0] = true;
  frame();
  io.MouseDown[0] = false;
  frame();
}

void HeadlessApp::drag(ImVec2 from, ImVec2 to, int steps) {
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = from;
  frame();
  io.MouseDown[0] = true;
  frame();
  for (int i = 1; i <= steps; ++i) {
    const float t = static_cast<float>(i) / static_cast<float>(steps);
    io.MousePos = ImVec2(from.x + t * (to.x - from.x), from.y + t * (to.y - from.y));
    frame();
  }
  io.MouseDown[0] = false;
  frame();
}

void HeadlessApp::settle() {
  int idle = 0;
  for (int i = 0; i < 2000 && idle < 8; ++i) {
    frame();
    idle = state().outcomes_job.busy() || state().tradeoff_job.busy() ? 0 : idle + 1;
    if (idle == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

ui::Image HeadlessApp::whole_redraw() {
  // (With a depth buffer, unlike the window: a frame drawn whole is the same either way.)
  if (!whole_) whole_ = std::make_unique<ui::FrameTarget>(width_, height_, 1);
  whole_->begin(kWindowBackground.x, kWindowBackground.y, kWindowBackground.z, kWindowBackground.w);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return whole_->read_pixels();
}

ui::Image HeadlessApp::screenshot() {
  frame();
  return window_->read_pixels();
}

}  // namespace es::studio::testing
