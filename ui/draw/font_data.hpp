#pragma once
// DejaVu Sans (ui/fonts/, Bitstream Vera licence), linked into the binary so that text and
// therefore the goldens do not depend on the fonts a machine happens to have.
#include <cstddef>

namespace es::ui {
const unsigned char* font_data();
std::size_t font_size();
}  // namespace es::ui
