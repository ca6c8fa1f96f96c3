#pragma once
// The reacher scene (Sec. III-A): links, joints, target and obstacles. All samples of an
// iteration are overlaid in their final configuration (the paper's Fig. 2), with the outcome
// joint of each marked; one rollout can be drawn solid at any step (animation).
#include <string>
#include <vector>

#include "engine/tasks/reacher/reacher_trace.hpp"
#include "ui/draw/camera.hpp"
#include "ui/draw/draw_list.hpp"
#include "ui/draw/font.hpp"

namespace es::ui {

struct ReacherSceneData {
  std::vector<ReacherTrace> samples;  // rollouts of one iteration, with traces
  bool overlay_final = true;          // draw every sample's last configuration
  int animated = -1;                  // sample drawn solid at `step` (-1: none)
  int step = -1;                      // -1: last step
  std::string title;
};

class ReacherView {
 public:
  // Shows the workspace (base, target, reach) with equal aspect in plot_area(panel).
  static Camera2D default_camera(const ReacherSceneData& data, const Rect& panel);
  // Draws into `panel` of the frame (axes in metres around the camera's viewport).
  static void draw(DrawList& dl, const ReacherSceneData& data, const Camera2D& cam, const Rect& panel,
                   const Font& font = default_font());
};

}  // namespace es::ui
