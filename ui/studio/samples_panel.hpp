#pragma once
#include "ui/studio/app_state.hpp"

namespace es::studio {
// The current iteration's samples (reward, outcome; selecting one replays it in the scene) and
// the "rank" view: a few outcome-diverse samples that the user reorders by drag and drop or
// marks best and worst, then confirms as one ranking event for the engine's feedback model.
void draw_samples_panel(AppState& st);
}  // namespace es::studio
