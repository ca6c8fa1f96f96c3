#include "ui/export/figures.hpp"

#include "engine/core/error.hpp"
#include "ui/export/png.hpp"
#include "ui/scenes/scene_registry.hpp"

namespace es::ui {

std::vector<FigureFile> build_figures(const std::vector<RunData>& runs) {
  std::vector<FigureFile> out;
  std::string with_figures;
  for (const TaskPictures& p : scene_registry()) {
    with_figures += (with_figures.empty() ? "" : ", ") + p.task;
    std::vector<const RunData*> of_task;
    for (const auto& r : runs) {
      if (r.task == p.task) of_task.push_back(&r);
    }
    if (of_task.empty() || !p.figures) continue;
    for (FigureFile& f : p.figures(of_task)) out.push_back(std::move(f));
  }
  if (out.empty()) throw InputError("no runs of a task with figures to make figures of (" + with_figures + ")");
  return out;
}

std::vector<std::filesystem::path> write_figures(OffscreenRenderer& renderer, const std::vector<RunData>& runs,
                                                 const std::filesystem::path& out_dir) {
  const auto figures = build_figures(runs);
  std::filesystem::create_directories(out_dir);
  std::vector<std::filesystem::path> written;
  for (const auto& f : figures) {
    const auto path = out_dir / (f.name + ".png");
    write_png(path, renderer.render(f.draw_list, f.width, f.height));
    written.push_back(path);
  }
  return written;
}

}  // namespace es::ui
