#pragma once
// The puck-shooting table from above: its walls, the goal strip split in thirds (the "goal-third"
// outcome's classes), every sample's puck path and where the puck stopped (the final-position
// outcome), and one rollout's arm, paddle and puck at any step (animation).
#include <string>
#include <vector>

#include "engine/tasks/puck/puck_trace.hpp"
#include "ui/draw/camera.hpp"
#include "ui/draw/draw_list.hpp"
#include "ui/draw/font.hpp"

namespace es::ui {

struct PuckSceneData {
  std::vector<PuckTrace> samples;  // rollouts of one iteration, with traces
  bool show_paths = true;          // every sample's puck path and final position
  int animated = -1;               // sample whose arm, paddle and puck are drawn at `step` (-1: none)
  int step = -1;                   // -1: the last step
  std::string title;
};

class PuckView {
 public:
  // The whole table with equal aspect in plot_area(panel).
  static Camera2D default_camera(const PuckSceneData& data, const Rect& panel);
  // The same from one rollout's table (null: the default table), without the data.
  static Camera2D table_camera(const PuckTrace* geometry, const Rect& panel);
  static void draw(DrawList& dl, const PuckSceneData& data, const Camera2D& cam, const Rect& panel,
                   const Font& font = default_font());
};

}  // namespace es::ui
