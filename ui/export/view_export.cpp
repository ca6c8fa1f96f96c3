#include "ui/export/view_export.hpp"

#include <charconv>
#include <cstdio>
#include <regex>
#include <string_view>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "ui/data/scenes.hpp"
#include "ui/export/png.hpp"
#include "ui/export/png_sequence.hpp"
#include "ui/scenes/scene_registry.hpp"
#include "ui/views/curves_view.hpp"
#include "ui/views/outcome_view.hpp"

namespace es::ui {

std::string parse_view(const std::string& name) {
  for (const auto& n : shared_view_names()) {
    if (n == name) return name;
  }
  for (const TaskPictures& p : scene_registry()) {
    for (const TaskView& v : p.views) {
      if (v.name == name) return name;
    }
  }
  throw InputError("unknown view '" + name + "' (valid: " + view_names() + ")");
}

std::pair<int, int> parse_size(const std::string& text, int min_width, int min_height) {
  const int max_side = limits::kMaxImageSide;
  auto side = [](std::string_view t, long long& out) {
    if (t.empty() || t.size() > 9) return false;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
    return ec == std::errc() && end == t.data() + t.size();
  };
  const auto x = text.find('x');
  long long w = 0, h = 0;
  const bool parsed = x != std::string::npos && side(std::string_view(text).substr(0, x), w) &&
                      side(std::string_view(text).substr(x + 1), h);
  if (!parsed || w < min_width || h < min_height || w > max_side || h > max_side) {
    throw InputError("bad size '" + text + "' (expected WIDTHxHEIGHT, e.g. 1280x720, width " +
                     std::to_string(min_width) + ".." + std::to_string(max_side) + ", height " +
                     std::to_string(min_height) + ".." + std::to_string(max_side) + ")");
  }
  return {static_cast<int>(w), static_cast<int>(h)};
}

namespace {
// The run's task's view called `name`; InputError when it is another task's view.
const TaskView& task_view(const RunData& run, const std::string& name) {
  if (const TaskPictures* p = find_pictures(run.task)) {
    for (const TaskView& v : p->views) {
      if (v.name == name) return v;
    }
  }
  (void)parse_view(name);  // an unknown name gets the list of them
  throw InputError("the " + name + " view does not fit task '" + run.task + "'");
}
}  // namespace

DrawList build_view(const RunData& run, const ExportRequest& r) {
  const bool curves = r.view == "curves";
  if (!curves) (void)trial_samples(run, r.trial, r.iteration);  // before any work
  const Rect frame{0, 0, static_cast<float>(r.width), static_cast<float>(r.height)};
  DrawList dl;
  if (curves) {
    CurvesData d = curves_from_runs({&run});
    d.title = run.label() + ": learning curves (" + run.task + ")";
    d.marker_iteration = r.iteration;
    CurvesView::draw(dl, d, frame);
  } else if (r.view == "outcomes") {
    const OutcomeViewData d = outcome_data(run, r.trial, r.iteration);
    OutcomeView::draw(dl, d, OutcomeView::default_camera(d, frame), frame);
  } else {
    task_view(run, r.view).draw(dl, run, r.trial, r.iteration, frame);
  }
  return dl;
}

void export_view(OffscreenRenderer& renderer, const RunData& run, const ExportRequest& r,
                 const std::filesystem::path& out) {
  const DrawList dl = build_view(run, r);
  write_png(out, renderer.render(dl, r.width, r.height));
}

std::vector<int> export_frames(OffscreenRenderer& renderer, const RunData& run, const ExportRequest& request,
                               const std::filesystem::path& out_dir) {
  if (request.view == "curves") {
    throw InputError("--frames draws the samples of each kept iteration; the curves view has none (use --iteration)");
  }
  const std::vector<int> iterations = run.sample_iterations(request.trial);
  (void)trial_samples(run, request.trial, iterations.front());  // the trial exists
  write_directory_atomically(out_dir, [&](const std::filesystem::path& staging) {
    std::string csv = "frame,iteration\n";
    PngSequenceWriter frames;  // the previous frame's PNG, encoded while this one renders
    for (std::size_t k = 0; k < iterations.size(); ++k) {
      ExportRequest r = request;
      r.iteration = iterations[k];
      Image image = renderer.render(build_view(run, r), r.width, r.height);
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05zu.png", k);
      frames.write(staging / name, std::move(image));  // rethrows the previous frame's failed write
      csv += std::to_string(k) + "," + std::to_string(iterations[k]) + "\n";
    }
    frames.finish();
    write_file_atomically(staging / "frames.csv", csv);
  });
  return iterations;
}

bool is_frame_file(const std::filesystem::path& entry) {
  static const std::regex frame(R"(frame_\d{5,}\.png|frames\.csv)");
  return std::regex_match(entry.filename().string(), frame);
}

}  // namespace es::ui
