#include "ui/studio/app.hpp"

#include <imgui.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "ui/draw/font_data.hpp"
#include "ui/studio/app_state.hpp"
#include "ui/studio/controls_panel.hpp"
#include "ui/studio/file_actions.hpp"
#include "ui/studio/outcome_panel.hpp"
#include "ui/studio/plots_panel.hpp"
#include "ui/studio/samples_panel.hpp"
#include "ui/studio/scene_panel.hpp"
#include "ui/studio/skills_panel.hpp"
#include "ui/studio/tradeoff_panel.hpp"

namespace es::studio {

namespace {

// Default layout in fractions of the display (first run; later runs restore imgui.ini):
// controls on the left, scene and outcomes on top, plots and samples below.
struct Slot {
  const char* name;
  float x, y, w, h;
};
constexpr Slot kLayout[] = {
    {"Controls", 0.0f, 0.0f, 0.23f, 1.0f},  {"Scene", 0.23f, 0.0f, 0.43f, 0.6f},
    {"Outcomes", 0.66f, 0.0f, 0.34f, 0.6f}, {"Plots", 0.23f, 0.6f, 0.52f, 0.4f},
    {"Samples", 0.75f, 0.6f, 0.25f, 0.4f},
};

void place(const char* name) {
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  for (const Slot& s : kLayout) {
    if (std::string_view(s.name) != name) continue;
    ImGui::SetNextWindowPos(ImVec2(s.x * d.x, s.y * d.y), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(s.w * d.x, s.h * d.y), ImGuiCond_FirstUseEver);
  }
}

}  // namespace

void setup_imgui_style(float font_size) {
  ImGuiIO& io = ImGui::GetIO();
  // The scene is drawn under the mouse: only title bars move windows.
  io.ConfigWindowsMoveFromTitleBarOnly = true;
  ImFontConfig cfg;
  cfg.FontDataOwnedByAtlas = false;  // the font lives in the binary (ui/draw/font_data)
  // Glyphs one texel a pixel on whole pixels, so that the atlas can be sampled nearest
  // (font_sampling.hpp); ImGui's default, three texels a pixel across and placed to a third of
  // a pixel, needs linear sampling.
  cfg.OversampleH = 1;
  cfg.PixelSnapH = true;
  static const ImWchar kRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x2212, 0};  // Latin, Greek, dashes
  io.Fonts->AddFontFromMemoryTTF(const_cast<unsigned char*>(ui::font_data()), static_cast<int>(ui::font_size()),
                                 font_size, &cfg, kRanges);
  ImGui::StyleColorsLight();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0.0f;
  style.FrameRounding = 3.0f;
  style.GrabRounding = 3.0f;
  style.WindowBorderSize = 1.0f;
  style.AntiAliasedLinesUseTex = false;  // needs the atlas sampled linear (font_sampling.hpp)
  style.ItemSpacing = ImVec2(6, 5);
  style.Colors[ImGuiCol_WindowBg] = ImVec4(0.97f, 0.97f, 0.97f, 1.0f);
  style.Colors[ImGuiCol_TitleBgActive] = ImVec4(0.20f, 0.38f, 0.60f, 1.0f);
  style.Colors[ImGuiCol_TitleBg] = ImVec4(0.55f, 0.64f, 0.75f, 1.0f);
  style.Colors[ImGuiCol_Text] = ImVec4(0.12f, 0.12f, 0.12f, 1.0f);
}

App::App(AppOptions options)
    : st_(std::make_unique<AppState>(std::move(options.config), options.start_paused, std::move(options.settings),
                                     std::move(options.picture_context))) {
  if (!options.session.empty()) {
    st_->session_path = options.session;
    load_session(*st_);
  }
}

App::~App() = default;

void App::frame() {
  AppState& st = *st_;
  // The panels take new snapshots at most as often as the pictures redraw for new data: a
  // learner publishes hundreds a second, more than anyone reads, and the window redraws only
  // what changed (retained_frame.hpp), so numbers that changed in every frame cost their lines
  // in every frame. A learner added, removed, switched to or loaded is shown at once.
  // So is the answer to a command (the user's own action: a confirmed ranking, a new beta).
  std::shared_ptr<const Snapshot> previous;
  std::vector<std::shared_ptr<const Snapshot>> latest;
  for (int k = 0; k < st.learners.size(); ++k) latest.push_back(st.learners.view(k));
  bool refresh =
      !st.frame_snapshot || st.time - st.shown_at >= st.live_redraw_interval || st.shown.size() != latest.size();
  for (std::size_t k = 0; k < latest.size() && !refresh; ++k) {
    refresh =
        st.shown_sessions[k] != &st.learners.at(static_cast<int>(k)) || st.shown[k]->commands != latest[k]->commands;
  }
  std::vector<std::shared_ptr<const Snapshot>> old_shown;  // freed on the picture thread too
  if (refresh) {
    old_shown = std::exchange(st.shown, std::move(latest));
    st.shown_sessions.clear();
    for (int k = 0; k < st.learners.size(); ++k) st.shown_sessions.push_back(&st.learners.at(k));
    st.shown_at = st.time;
  }
  if (refresh || st.frame_snapshot != st.shown[st.learners.active_index()])
    previous = std::exchange(st.frame_snapshot, st.shown[st.learners.active_index()]);
  // Each snapshot's messages (warnings, rejected commands) go to the log once.
  for (int k = 0; k < st.learners.size(); ++k) {
    const auto s = st.learners.at(k).snapshot();
    const Snapshot*& seen = st.seen[&st.learners.at(k)];
    if (seen == s.get()) continue;
    seen = s.get();
    for (const auto& m : s->messages)
      st.warning((st.learners.size() > 1 ? "learner " + std::to_string(k + 1) + ": " : "") + m);
  }
  if (st.pictures && !st.pictures_failure_shown && st.pictures->has_failed()) {
    st.warning("pictures are drawn on the UI thread (the picture thread stopped: " + st.pictures->failed() + ")");
    st.pictures_failure_shown = true;
  }
  poll_saves(st);
  update_skills(st, *st.frame_snapshot);
  update_tradeoff(st);
  const ImGuiIO& io = ImGui::GetIO();
  st.time += io.DeltaTime;
  st.data_redraw_done = false;
  if (!io.WantTextInput && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false)) {
    st.paused = !st.paused;
    st.learners.set_paused(st.paused);
  }
  place("Controls");
  draw_controls_panel(st);
  place("Scene");
  draw_scene_panel(st);
  place("Outcomes");
  draw_outcome_panel(st);
  place("Plots");
  draw_plots_panel(st);
  place("Samples");
  draw_samples_panel(st);
  // Snapshots no longer shown are freed on the picture thread (PictureThread::release).
  std::vector<std::shared_ptr<const void>> retired = st.learners.take_retired();
  if (previous) retired.push_back(std::move(previous));
  for (auto& o : old_shown) retired.push_back(std::move(o));
  if (st.pictures) st.pictures->release(std::move(retired));
}

void App::after_swap() {
  if (st_->pictures) st_->pictures->wake();
}

LearnerSet& App::learners() {
  return st_->learners;
}
AppSettings& App::settings() {
  return st_->settings;
}
AppState& App::state() {
  return *st_;
}

std::optional<WidgetRect> App::widget(const std::string& name) const {
  const auto it = st_->widgets.find(name);
  if (it == st_->widgets.end()) return std::nullopt;
  return it->second;
}

std::optional<std::filesystem::path> App::take_window_screenshot_request() {
  auto p = std::move(st_->window_screenshot);
  st_->window_screenshot.reset();
  return p;
}

void App::request_window_screenshot(const std::filesystem::path& path) {
  if (path.empty()) {
    es::studio::request_window_screenshot(*st_);
  } else {
    st_->window_screenshot = path;
  }
}

void App::screenshot_done(const std::filesystem::path& path, const std::string& error) {
  if (error.empty()) {
    st_->message("wrote " + path.string());
  } else {
    st_->message("window screenshot " + path.string() + " failed: " + error, true);
  }
}

void App::request_quit() {
  st_->quit = true;
}
bool App::quit_requested() const {
  return st_->quit;
}
void App::set_frame_time(double ms) {
  // A mean shown twice a second: a number that changes in every frame cannot be read, and it
  // would make its line part of every frame's redraw (retained_frame.hpp).
  AppState& st = *st_;
  st.frame_ms_sum += ms;
  ++st.frame_ms_count;
  if (st.time - st.frame_ms_at >= 0.5) {
    st.frame_ms = st.frame_ms_sum / st.frame_ms_count;
    st.frame_ms_sum = 0.0;
    st.frame_ms_count = 0;
    st.frame_ms_at = st.time;
    st.redraw_ms[0] = 1e3 * std::max(st.scene.cost(), st.scene_3d.cost());
    st.redraw_ms[1] = 1e3 * st.outcomes.cost();
    st.redraw_ms[2] = 1e3 * st.curves.cost();
  }
}
void App::set_idle(bool idle) {
  st_->idle = idle;
}

}  // namespace es::studio
