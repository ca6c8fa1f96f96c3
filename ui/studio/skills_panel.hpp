#pragma once
#include "ui/studio/app_state.hpp"

namespace es::studio {
// The "Skills" tab of the Samples panel: the skill library collected from the active learner
// (saved as `empowered library build` writes one), the skill picked by clicking an outcome in
// the Outcomes view, and for table tennis a match of rallies against a predicting opponent,
// whose running score the scene's "rally" camera shows.
void draw_skills_section(AppState& st, const Snapshot& s);
// Starts picking the skill for `target` (a click in the Outcomes view, in the reacher's workspace
// or on the table top), with the refinement the Skills tab sets; logs what happens.
void request_pick(AppState& st, const Snapshot& s, const Vec& target);
// Whether clicks in the scene are outcomes: 2-D outcome spaces in metres are points of the
// scene's plane (the reacher's joint positions, the table tennis landing point).
bool scene_outcomes(const Snapshot& s);
// Polls the skill jobs; called once per frame before the panels.
void update_skills(AppState& st, const Snapshot& s);
}  // namespace es::studio
