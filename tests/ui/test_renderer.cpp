#include "tests/ui/test_renderer.hpp"

#include "tests/ui/golden.hpp"

namespace es::ui::testing {
OffscreenRenderer& renderer() {
  static OffscreenRenderer r;
  static const bool recorded = [] {
    record_renderer(r.info().renderer, r.info().version);
    return true;
  }();
  (void)recorded;
  return r;
}
}  // namespace es::ui::testing
