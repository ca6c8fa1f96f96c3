#pragma once
// `empowered export`: one view of a run directory as a PNG.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/limits.hpp"
#include "ui/data/run_data.hpp"
#include "ui/draw/draw_list.hpp"
#include "ui/export/offscreen_renderer.hpp"

namespace es::ui {

// A view's name as `export --view` takes it: one of a task's views (ui/scenes/scene_registry.hpp)
// or a shared one ("outcomes", "curves"); returns it, or es::InputError listing the valid names.
std::string parse_view(const std::string& name);
// "1280x720", strictly (decimal digits, nothing else, no wrapping: 4294967312x720 is refused, not
// 16x720), each side in [min, limits::kMaxImageSide]; es::InputError for anything else.
std::pair<int, int> parse_size(const std::string& text, int min_width = limits::kMinExportSide,
                               int min_height = limits::kMinExportSide);

struct ExportRequest {
  std::string view = "outcomes";
  int trial = 0;
  int iteration = -1;  // -1: the last (the only one a run directory keeps samples of)
  int width = 1280, height = 720;
};

// The view's draw list for a whole frame of the requested size.
DrawList build_view(const RunData& run, const ExportRequest& request);
void export_view(OffscreenRenderer& renderer, const RunData& run, const ExportRequest& request,
                 const std::filesystem::path& out);

// `export --frames`: the view at every iteration of `request.trial` whose samples the run kept
// (RunData::sample_iterations), as out_dir/frame_00000.png, frame_00001.png, ... (consecutive, as
// a video encoder reads them) and out_dir/frames.csv (frame,iteration). The directory is written
// as a whole; each frame is encoded on a second thread while the next one renders. Returns the
// iterations drawn.
std::vector<int> export_frames(OffscreenRenderer& renderer, const RunData& run, const ExportRequest& request,
                               const std::filesystem::path& out_dir);
// The files export_frames writes (frame_NNNNN.png, frames.csv): what it may replace.
bool is_frame_file(const std::filesystem::path& entry);

}  // namespace es::ui
