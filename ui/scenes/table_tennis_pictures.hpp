#pragma once
// The table tennis task's pictures (Sec. III-B): the "table-tennis" view (the robot and the ball
// paths in 3-D), the "table-top" view (landing points from above) and Figs. 5-8.
#include <vector>

#include "ui/data/run_data.hpp"
#include "ui/scenes/scene_registry.hpp"
#include "ui/views/table_tennis_view.hpp"

namespace es::ui {

// The samples of `trial` at `iteration` (-1: the last) of a table tennis run, simulated again.
TableTennisSceneData table_tennis_scene(const RunData& run, int trial, int iteration = -1);

void register_table_tennis_pictures(std::vector<TaskPictures>& entries);

}  // namespace es::ui
