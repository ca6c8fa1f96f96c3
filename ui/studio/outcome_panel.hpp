#pragma once
#include "ui/studio/app_state.hpp"

namespace es::studio {
// The outcome view of the active learner: its samples' outcomes, the RBF centres, and a heatmap
// of either the learned density p(o) or the utility learned from the user's rankings; in
// compare mode the other learners' outcomes in their colours.
void draw_outcome_panel(AppState& st);
}  // namespace es::studio
