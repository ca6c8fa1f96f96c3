#pragma once
// The table seen from above with the landing points of the returned balls of all samples
// (the paper's Fig. 7).
#include <string>

#include "ui/draw/camera.hpp"
#include "ui/draw/draw_list.hpp"
#include "ui/draw/font.hpp"
#include "ui/views/table_tennis_view.hpp"

namespace es::ui {

class TableTopView {
 public:
  static Camera2D default_camera(const TableTennisSceneData& data, const Rect& panel);
  static void draw(DrawList& dl, const TableTennisSceneData& data, const Camera2D& cam, const Rect& panel,
                   const Font& font = default_font());
};

}  // namespace es::ui
