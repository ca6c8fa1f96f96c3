#pragma once
// The reacher's pictures (Sec. III-A): the "reacher" view (every sample's final arm
// configuration over the workspace) and Figs. 1-3.
#include <vector>

#include "ui/data/run_data.hpp"
#include "ui/scenes/scene_registry.hpp"
#include "ui/views/reacher_view.hpp"

namespace es::ui {

// The samples of `trial` at `iteration` (-1: the last) of a reacher run, simulated again.
ReacherSceneData reacher_scene(const RunData& run, int trial, int iteration = -1);

void register_reacher_pictures(std::vector<TaskPictures>& entries);

}  // namespace es::ui
