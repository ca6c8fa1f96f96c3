// The density map's colour scale: linear for a density spread over its domain (the synthetic
// golden's), log for one whose peak a linear scale would leave alone in the dark (the same
// density sharpened), none for a view without a density.
#include <gtest/gtest.h>

#include "tests/ui/synthetic.hpp"
#include "ui/views/outcome_view.hpp"

namespace es::ui {
namespace {

TEST(OutcomeScale, LinearForASpreadDensityLogForAPeakedOne) {
  OutcomeViewData d = testing::synthetic_outcomes_2d(testing::synthetic_reacher());
  ASSERT_TRUE(d.update.has_value());
  const Rect panel{0, 0, 1280, 720};
  const Camera2D cam = OutcomeView::default_camera(d, panel);
  EXPECT_FALSE(OutcomeView::density_on_log_scale(d, cam));

  // p ~ exp(-mu.phi/beta): 20 times the multipliers raise the density to the 20th power, a peak
  // that leaves the rest of the domain under 5% of it.
  d.update->mu *= 20.0;
  EXPECT_TRUE(OutcomeView::density_on_log_scale(d, cam));

  d.update.reset();
  EXPECT_FALSE(OutcomeView::density_on_log_scale(d, cam));
}

}  // namespace
}  // namespace es::ui
