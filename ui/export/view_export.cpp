#include "ui/export/view_export.hpp"

#include <cstdio>

#include "engine/core/error.hpp"
#include "ui/data/scenes.hpp"
#include "ui/export/png.hpp"
#include "ui/views/curves_view.hpp"
#include "ui/views/outcome_view.hpp"
#include "ui/views/reacher_view.hpp"
#include "ui/views/table_tennis_view.hpp"
#include "ui/views/table_top_view.hpp"

namespace es::ui {

ViewKind parse_view(const std::string& name) {
  if (name == "reacher") return ViewKind::kReacher;
  if (name == "table-tennis") return ViewKind::kTableTennis;
  if (name == "table-top") return ViewKind::kTableTop;
  if (name == "outcomes") return ViewKind::kOutcomes;
  if (name == "curves") return ViewKind::kCurves;
  throw InputError("unknown view '" + name + "' (valid: reacher, table-tennis, table-top, outcomes, curves)");
}

std::pair<int, int> parse_size(const std::string& text) {
  int w = 0, h = 0;
  char rest = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &rest) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192) {
    throw InputError("bad size '" + text + "' (expected WIDTHxHEIGHT, e.g. 1280x720, each 16..8192)");
  }
  return {w, h};
}

DrawList build_view(const RunData& run, const ExportRequest& r) {
  if (r.iteration >= 0 && r.view != ViewKind::kCurves && r.iteration != run.last_iteration()) {
    throw InputError("run " + run.dir.string() + " keeps the samples of iteration " +
                     std::to_string(run.last_iteration()) + " only (asked for " + std::to_string(r.iteration) + ")");
  }
  const Rect frame{0, 0, static_cast<float>(r.width), static_cast<float>(r.height)};
  DrawList dl;
  switch (r.view) {
    case ViewKind::kReacher: {
      const ReacherSceneData d = reacher_scene(run, r.trial);
      ReacherView::draw(dl, d, ReacherView::default_camera(d, frame), frame);
      break;
    }
    case ViewKind::kTableTennis: {
      const TableTennisSceneData d = table_tennis_scene(run, r.trial);
      TableTennisView::draw(dl, d, TableTennisView::default_camera(frame), frame);
      break;
    }
    case ViewKind::kTableTop: {
      TableTennisSceneData d = table_tennis_scene(run, r.trial);
      d.title = run.label() + ": landing points, iteration " + std::to_string(run.last_iteration());
      TableTopView::draw(dl, d, TableTopView::default_camera(d, frame), frame);
      break;
    }
    case ViewKind::kOutcomes: {
      const OutcomeViewData d = outcome_data(run, r.trial);
      OutcomeView::draw(dl, d, OutcomeView::default_camera(d, frame), frame);
      break;
    }
    case ViewKind::kCurves: {
      CurvesData d = curves_from_runs({&run});
      d.title = run.label() + ": learning curves (" + run.task + ")";
      d.marker_iteration = r.iteration;
      CurvesView::draw(dl, d, frame);
      break;
    }
  }
  return dl;
}

void export_view(OffscreenRenderer& renderer, const RunData& run, const ExportRequest& r,
                 const std::filesystem::path& out) {
  const DrawList dl = build_view(run, r);
  write_png(out, renderer.render(dl, r.width, r.height));
}

}  // namespace es::ui
