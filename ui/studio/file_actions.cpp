#include "ui/studio/file_actions.hpp"

#include <cstdio>

#include "engine/learning/experiment.hpp"
#include "ui/export/png.hpp"
#include "ui/studio/run_export.hpp"
#include "ui/studio/scenes/live_scene.hpp"

namespace es::studio {

namespace {
// Runs `f`, turning any exception into a log line that names the action.
template <class F>
void attempt(AppState& st, const std::string& what, F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    st.message(what + " failed: " + e.what(), true);
  }
}
}  // namespace

std::filesystem::path next_output_file(const AppState& st, const std::string& stem) {
  const std::filesystem::path dir = st.settings.output_dir;
  for (int i = 1;; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "%s-%04d.png", stem.c_str(), i);
    if (!std::filesystem::exists(dir / name)) return dir / name;
  }
}

void save_session(AppState& st) {
  attempt(st, "save " + st.session_path, [&] {
    const std::filesystem::path p = st.session_path;
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
    st.pending_saves.emplace_back(st.session_path, st.learners.active().save(st.session_path));
    st.message("saving session to " + st.session_path + " ...");
  });
}

void poll_saves(AppState& st) {
  auto& v = st.pending_saves;
  for (auto it = v.begin(); it != v.end();) {
    if (!job_ready(it->second)) {
      ++it;
      continue;
    }
    const std::string error = it->second.get();
    if (error.empty()) {
      st.message("saved session to " + it->first);
    } else {
      st.message("save " + it->first + " failed: " + error, true);
    }
    it = v.erase(it);
  }
}

void load_session(AppState& st) {
  attempt(st, "load " + st.session_path, [&] {
    // The file is read and checked completely before the running learner is replaced.
    auto session = LearningSession::load(st.session_path, st.paused);
    st.learners.replace_active(std::move(session));
    st.rank.clear();
    st.selected_sample = 0;
    st.message("loaded session from " + st.session_path);
  });
}

void export_run(AppState& st) {
  attempt(st, "export to " + st.export_dir, [&] {
    const ExperimentResult r = experiment_result(*st.learners.active_snapshot());
    write_run_directory(r, st.export_dir);
    st.message("exported run directory " + st.export_dir + " (try: empowered export --run " + st.export_dir + ")");
  });
}

void screenshot_viewport(AppState& st) {
  attempt(st, "viewport screenshot", [&] {
    if (!st.frame_snapshot) throw std::runtime_error("no learner to show yet");
    const ViewCanvas& scene = st.*live_scene(st.frame_snapshot->config.task).canvas;
    if (!scene.ready()) throw std::runtime_error("the scene has not been drawn yet");
    std::filesystem::create_directories(st.settings.output_dir);
    const auto path = next_output_file(st, "viewport");
    ui::write_png(path, scene.read_pixels());
    st.message("wrote " + path.string());
  });
}

void request_window_screenshot(AppState& st) {
  attempt(st, "window screenshot", [&] {
    std::filesystem::create_directories(st.settings.output_dir);
    st.window_screenshot = next_output_file(st, "window");
  });
}

}  // namespace es::studio
