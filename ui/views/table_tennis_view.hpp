#pragma once
// The table tennis scene in 3-D with lighting: table with lines, net, robot links, racket and
// ball of one rollout at a time step, and the ball paths of all samples (the paper's Fig. 6).
#include <string>
#include <vector>

#include "engine/tasks/table_tennis/table_tennis_trace.hpp"
#include "ui/draw/camera.hpp"
#include "ui/draw/draw_list.hpp"
#include "ui/draw/font.hpp"

namespace es::ui {

struct TableTennisSceneData {
  std::vector<TableTennisTrace> samples;
  bool show_paths = true;  // ball paths of all samples
  int animated = 0;        // sample whose robot, racket and ball are drawn (-1: none)
  int step = -1;           // index into its sampled path and poses; -1: at the hit (or the end)
  std::string title;
  std::string counted = "samples";  // what the traces are, in the top view's legend (e.g. "rallies")
};

class TableTennisView {
 public:
  // Looks at the table from the side and above, the robot on the right.
  static OrbitCamera default_camera(const Rect& panel);
  static void draw(DrawList& dl, const TableTennisSceneData& data, const OrbitCamera& cam, const Rect& panel,
                   const Font& font = default_font());
};

// Geometry shared by the 3-D and top views.
Color returned_path_color(const TableTennisTrace& t);

}  // namespace es::ui
