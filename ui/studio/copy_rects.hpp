#pragma once
// The rectangles a frame's present copies to the screen: its damage, with two rectangles merged
// where one copy of their union costs less than a copy of each.
//
// Why: under Xvfb each copy (glXCopySubBufferMESA) is a flush, an XShmPutImage and an XSync, a
// round trip to the server. Timed on the 2-core machine (table tennis, idle learning window, 971
// copies): 0.033 ms median for copies of at most 2000 pixels, 0.038 ms at 7700 and 0.10 ms at
// 199000, so about 0.03 ms a copy and 0.034 ms per 100000 pixels: a copy is worth about 90000
// pixels. kPixelsPerCopy takes half that, as the fit is one machine's and pixels copied twice
// or for nothing cost the server the same.
//
// The damage's rectangles are at most FrameDamage::kMaxRects, so the pairwise search is cheap.
#include <cstdint>
#include <vector>

#include "ui/studio/frame_damage.hpp"

namespace es::studio {

inline constexpr std::int64_t kPixelsPerCopy = 45000;

// `rects` with pairs merged, the pair whose union adds the fewest pixels first, while a merge adds
// at most `pixels_per_copy` pixels. Every pixel of `rects` is in the result; none is empty.
std::vector<PixelRect> rects_to_copy(std::vector<PixelRect> rects, std::int64_t pixels_per_copy = kPixelsPerCopy);

}  // namespace es::studio
