#pragma once
#include "ui/app/app_state.hpp"

namespace es::app {
// The "Skills" tab of the Samples panel: the skill library collected from the active learner
// (saved as `empowered library build` writes one), the skill picked by clicking an outcome in
// the Outcomes view, and for table tennis a match of rallies against a predicting opponent,
// whose running score the scene's "rally" camera shows.
void draw_skills_section(AppState& st, const Snapshot& s);
// Polls the skill jobs; called once per frame before the panels.
void update_skills(AppState& st, const Snapshot& s);
}  // namespace es::app
