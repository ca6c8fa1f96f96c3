#pragma once
// Fixed synthetic states for the golden tests: plain engine traces built from closed-form
// geometry and a private random generator, so the goldens depend on the renderer only, not on
// the learning code that other issues keep changing.
#include <vector>

#include "ui/views/curves_view.hpp"
#include "ui/views/outcome_view.hpp"
#include "ui/views/reacher_view.hpp"
#include "ui/views/table_tennis_view.hpp"

namespace es::ui::testing {

// 50 five-link arms that all reach (4.5, 0) with a spread of middle-joint positions (Fig. 2).
ReacherSceneData synthetic_reacher(int samples = 50, unsigned seed = 7);
// The middle joints of synthetic_reacher() with 20 RBF centres and a learned density (Fig. 3).
OutcomeViewData synthetic_outcomes_2d(const ReacherSceneData& scene);
OutcomeViewData synthetic_outcomes_1d();
OutcomeViewData synthetic_outcomes_finite();
// Served balls returned by a mirror-law racket towards spread-out targets (Figs. 6, 7).
TableTennisSceneData synthetic_table_tennis(int samples = 50, unsigned seed = 3);
// Three runs with five trials each (Figs. 1, 5).
CurvesData synthetic_curves();

}  // namespace es::ui::testing
