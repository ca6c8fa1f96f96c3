#pragma once
// Golden-image comparison for the renderer tests.
//   - tolerance: a pixel differs when any channel differs by more than max_channel_diff; the
//     test fails when more than max_differing_fraction of the pixels differ (or sizes differ);
//   - a failure writes NAME.candidate.png and NAME.diff.png (differences amplified) into
//     ES_TEST_OUTPUT_DIR; a missing golden fails and writes the candidate;
//   - ES_UPDATE_GOLDENS=1 overwrites tests/golden/NAME.png and records the renderer in
//     tests/golden/RENDERER.txt instead of comparing.
#include <string>

#include "ui/gl/image.hpp"

namespace es::ui::testing {

struct Tolerance {
  int max_channel_diff = 5;               // out of 255
  double max_differing_fraction = 0.001;  // 0.1 % of the pixels
};

struct Comparison {
  bool same_size = false;
  long differing = 0;  // pixels over the channel threshold
  double fraction = 0;
  int max_diff = 0;
  bool passes(const Tolerance& t) const { return same_size && fraction <= t.max_differing_fraction; }
};

Comparison compare_images(const Image& a, const Image& b, const Tolerance& t);
// Differences scaled by `gain` on a dimmed copy of `b`, for looking at.
Image diff_image(const Image& a, const Image& b, int gain = 16);

bool updating_goldens();
// Compares `candidate` with tests/golden/<name>.png (or updates it); returns an empty string on
// success, otherwise a message saying what failed and where the candidate and diff are.
std::string check_golden(const std::string& name, const Image& candidate, const Tolerance& t = {});
// Writes tests/golden/RENDERER.txt (renderer, GL and Mesa version) when updating goldens.
void record_renderer(const std::string& renderer, const std::string& version);

}  // namespace es::ui::testing
