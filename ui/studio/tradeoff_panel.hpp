#pragma once
// The Trade-off tab of the Plots panel (issue 13): a sweep's front, reward against outcome
// entropy per setting (ui/export/front_figure's left panel), from a sweep directory opened here or
// a small sweep started in the background from the live learner's settings, redrawn as points
// finish. Hovering a point shows its numbers; clicking loads its first seed's final samples,
// which the Outcomes view shows beside the live learner's.
#include "ui/studio/app_state.hpp"

namespace es::studio {

// Polls the sweep's jobs (each frame, whether the tab is shown or not).
void update_tradeoff(AppState& st);
// The tab's contents.
void draw_tradeoff_section(AppState& st, const Snapshot& s);
// The colour of the loaded point's samples in the Outcomes view.
ui::Color tradeoff_color();

}  // namespace es::studio
