#include "ui/studio/copy_rects.hpp"

#include <algorithm>
#include <limits>

namespace es::studio {

std::vector<PixelRect> rects_to_copy(std::vector<PixelRect> rects, std::int64_t pixels_per_copy) {
  std::erase_if(rects, [](const PixelRect& r) { return r.empty(); });
  while (rects.size() > 1) {
    std::size_t bi = 0, bj = 1;
    std::int64_t best = std::numeric_limits<std::int64_t>::max();
    for (std::size_t i = 0; i < rects.size(); ++i) {
      for (std::size_t j = i + 1; j < rects.size(); ++j) {
        // (Negative where the two overlap by more than the union adds: merging saves pixels too.)
        const std::int64_t added = rects[i].united(rects[j]).area() - rects[i].area() - rects[j].area();
        if (added < best) best = added, bi = i, bj = j;
      }
    }
    if (best > pixels_per_copy) break;
    rects[bi] = rects[bi].united(rects[bj]);
    rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(bj));
  }
  return rects;
}

}  // namespace es::studio
