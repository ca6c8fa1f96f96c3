#pragma once
// The puck-shooting task's pictures: the "puck" view (the table from above with every sample's
// puck path and resting place) and Figs. 9-11 (curves, puck paths, outcomes).
#include <vector>

#include "ui/data/run_data.hpp"
#include "ui/scenes/scene_registry.hpp"
#include "ui/views/puck_view.hpp"

namespace es::ui {

// The samples of `trial` at `iteration` (-1: the last) of a puck run, simulated again.
PuckSceneData puck_scene(const RunData& run, int trial, int iteration = -1);

void register_puck_pictures(std::vector<TaskPictures>& entries);

}  // namespace es::ui
