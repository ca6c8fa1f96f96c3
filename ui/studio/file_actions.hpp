#pragma once
// The controls panel's file buttons. Each reports success or a clear error in the log and
// never throws: a broken or foreign file leaves the app running as it was.
#include "ui/studio/app_state.hpp"

namespace es::studio {
void save_session(AppState& st);
void poll_saves(AppState& st);  // reports finished saves (each frame)
void load_session(AppState& st);
void export_run(AppState& st);
void screenshot_viewport(AppState& st);
// The whole window: the platform reads its framebuffer back after drawing this frame.
void request_window_screenshot(AppState& st);
// A numbered file name in the output directory ("viewport-0003.png").
std::filesystem::path next_output_file(const AppState& st, const std::string& stem);
}  // namespace es::studio
