#pragma once
#include "ui/studio/app_state.hpp"

namespace es::studio {
// Task, algorithm, beta/epsilon/alpha, samples, outcome space, run controls, compare learners,
// files and the message log.
void draw_controls_panel(AppState& st);
}  // namespace es::studio
