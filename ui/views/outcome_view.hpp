#pragma once
// The outcome view: the samples' outcomes as points, the RBF feature centres, and a heatmap of
// the learned outcome density p(o) ~ exp(-mu.phi(o)/beta) over the outcome domain (the paper's
// Fig. 3, left). One-dimensional outcomes become a histogram with the density on top (Fig. 8);
// finite spaces a bar chart over the classes.
#include <optional>
#include <string>
#include <vector>

#include "engine/core/types.hpp"
#include "engine/tasks/outcome_space.hpp"
#include "ui/data/run_data.hpp"
#include "ui/draw/camera.hpp"
#include "ui/draw/draw_list.hpp"
#include "ui/draw/font.hpp"

namespace es::ui {

struct OutcomeViewData {
  Mat points;  // N x d; a finite space stores the class index in column 0
  Vec rewards;
  bool finite = false;
  std::vector<std::string> class_labels;
  std::optional<LastUpdate> update;  // centres, bandwidths, mu, beta; none for REPS/MORE
  Vec lo, hi;                        // outcome domain to show
  std::vector<std::string> axis_names = {"o\u2081", "o\u2082"};
  std::string unit = "m";
  std::string title;

  // The space's kind, class labels, unit, domain and axis names.
  void describe(const OutcomeSpace& space);
};

// log p(o) up to a constant, for the rows of `points` (empty if there is no learned density).
Vec outcome_log_density(const LastUpdate& update, const Mat& points);

class OutcomeView {
 public:
  static Camera2D default_camera(const OutcomeViewData& data, const Rect& panel);
  static void draw(DrawList& dl, const OutcomeViewData& data, const Camera2D& cam, const Rect& panel,
                   const Font& font = default_font());
  // Whether the 2-D density map is drawn on a log scale (3 decades of p/max, the colour bar
  // ticked 0.001 ... 1): when under a tenth of the integration domain in view is above 5% of the
  // peak, which a linear scale would draw in one dark colour. False without a density.
  static bool density_on_log_scale(const OutcomeViewData& data, const Camera2D& cam);
};

}  // namespace es::ui
