#pragma once
#include "ui/studio/app_state.hpp"

namespace es::studio {
// Live learning curves (mean reward, policy entropy, outcome entropy) of every learner,
// overlaid in the learners' colours, with a marker at the active learner's iteration.
void draw_plots_panel(AppState& st);
}  // namespace es::studio
