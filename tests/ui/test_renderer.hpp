#pragma once
// One headless renderer for the whole test binary (a context per test would only cost time).
#include "ui/export/offscreen_renderer.hpp"

namespace es::ui::testing {
OffscreenRenderer& renderer();
}  // namespace es::ui::testing
