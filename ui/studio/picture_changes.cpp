#include "ui/studio/picture_changes.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "ui/studio/copy_rects.hpp"

namespace es::studio {

namespace {

// The pictures are compared in bands of rows and, within a band, tiles of columns: a band's
// runs of tiles that differ are one rectangle each (as tight as their differing pixels), so two
// things that move apart in the same rows (the arm and a label) do not make one wide rectangle.
constexpr int kBandRows = 16, kTileColumns = 32;
// Past this many rectangles before merging, each band's become one (merging costs pairs squared).
constexpr std::size_t kMaxBeforeMerge = 64;

}  // namespace

PictureChanges changed_pixels(const ui::BgraImage& before, const ui::BgraImage& after, std::size_t max_rects) {
  const int w = after.width, h = after.height;
  if (before.width != w || before.height != h || w <= 0 || h <= 0) return PictureChanges{};
  const std::size_t row_bytes = std::size_t{4} * static_cast<std::size_t>(w);
  const int tiles = (w + kTileColumns - 1) / kTileColumns;
  std::vector<PixelRect> found;
  std::vector<PixelRect> tile(static_cast<std::size_t>(tiles));  // this band's differing pixels, per tile
  for (int band = 0; band < h; band += kBandRows) {
    std::fill(tile.begin(), tile.end(), PixelRect{});
    for (int y = band; y < std::min(band + kBandRows, h); ++y) {
      const std::uint8_t* a = before.bgra.data() + static_cast<std::size_t>(y) * row_bytes;
      const std::uint8_t* b = after.bgra.data() + static_cast<std::size_t>(y) * row_bytes;
      if (std::memcmp(a, b, row_bytes) == 0) continue;
      for (int t = 0; t < tiles; ++t) {
        const int x0 = t * kTileColumns, x1 = std::min(x0 + kTileColumns, w);
        const std::size_t at = std::size_t{4} * static_cast<std::size_t>(x0);
        if (std::memcmp(a + at, b + at, std::size_t{4} * static_cast<std::size_t>(x1 - x0)) == 0) continue;
        int first = x0, last = x1 - 1;
        while (std::memcmp(a + 4 * first, b + 4 * first, 4) == 0) ++first;
        while (std::memcmp(a + 4 * last, b + 4 * last, 4) == 0) --last;
        tile[static_cast<std::size_t>(t)] = tile[static_cast<std::size_t>(t)].united({first, y, last + 1, y + 1});
      }
    }
    // Each run of neighbouring tiles that differ: one rectangle.
    PixelRect run;
    for (int t = 0; t <= tiles; ++t) {
      if (t < tiles && !tile[static_cast<std::size_t>(t)].empty()) {
        run = run.united(tile[static_cast<std::size_t>(t)]);
      } else if (!run.empty()) {
        found.push_back(run);
        run = PixelRect{};
      }
    }
  }
  if (found.size() > kMaxBeforeMerge) {
    std::vector<PixelRect> bands;
    for (const PixelRect& r : found) {
      if (!bands.empty() && bands.back().y0 / kBandRows == r.y0 / kBandRows) {
        bands.back() = bands.back().united(r);
      } else {
        bands.push_back(r);
      }
    }
    found.swap(bands);
  }
  // Two rectangles are one where their union adds fewer pixels than a copy is worth, as for the
  // present's copies (copy_rects.hpp): each rectangle is a copy into the frame and one to the
  // screen, and several small ones cost more than the few pixels they spare.
  PictureChanges changes{false, {}};
  for (const PixelRect& r : rects_to_copy(std::move(found))) add_merging(changes.rects, r, max_rects);
  return changes;
}

PictureChanges changes_over_both(const PictureChanges& first, const PictureChanges& then, std::size_t max_rects) {
  if (first.every_pixel || then.every_pixel) return PictureChanges{};
  PictureChanges both = first;
  for (const PixelRect& r : then.rects) add_merging(both.rects, r, max_rects);
  return both;
}

}  // namespace es::studio
