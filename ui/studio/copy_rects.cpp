#include "ui/studio/copy_rects.hpp"

namespace es::studio {

std::vector<PixelRect> rects_to_copy(std::vector<PixelRect> rects, std::int64_t pixels_per_copy) {
  std::erase_if(rects, [](const PixelRect& r) { return r.empty(); });
  while (rects.size() > 1) {
    const RectPair pair = cheapest_pair(rects);
    if (pair.added > pixels_per_copy) break;
    merge_pair(rects, pair);
  }
  return rects;
}

}  // namespace es::studio
