#pragma once
// Which pixels of a canvas's picture differ from its picture before. A new picture of the scene
// arrives in most frames of a learning window (its replay moves), and the window copied all of
// it into the frame and then to the screen: 197k pixels in 111 of 200 idle table tennis frames,
// the frames that set the window's p95. Between two such pictures the replay's arm, ball or
// puck moves: the rows that differ, each from its first to its last differing pixel, were 3-9%
// of the picture (reacher, table tennis, puck; their bounding box 29-32%), the outcomes' 2-15%,
// the curves' 41-47%. The picture thread finds those pixels (off the UI thread), the canvas
// uploads only them into its texture and tells the kept frame (retained_frame.hpp) that they
// changed, which the draw lists cannot show: the texture keeps its name.
//
// Exact: every pixel that differs lies in one of the rectangles; the pixels they add beside
// those are the same in both pictures, so copying them too changes nothing.
#include <cstddef>
#include <vector>

#include "ui/gl/image.hpp"
#include "ui/studio/frame_damage.hpp"

namespace es::studio {

// At most this many rectangles a picture (more are merged, the pair whose union adds the fewest
// pixels first): each is a copy into the frame and one to the screen. Fewer where a union adds
// fewer pixels than a copy is worth (kPixelsPerCopy, copy_rects.hpp): with every piece kept
// apart, an interactive frame's present took 0.16-0.21 ms against 0.10-0.15 with the picture
// copied whole; merged so, 0.08-0.11 against 0.10-0.13 (three interleaved runs a task each).
inline constexpr std::size_t kMaxPictureChanges = 4;

// The pixels of a picture that differ from the one before it.
struct PictureChanges {
  bool every_pixel = true;       // a first picture, a new size
  std::vector<PixelRect> rects;  // else: rectangles holding every pixel that differs (none: the same picture)
  bool none() const { return !every_pixel && rects.empty(); }
};

// The pixels of `after` that differ from `before` (row 0 at the top), in at most `max_rects`
// rectangles, none empty; every pixel where the sizes differ.
PictureChanges changed_pixels(const ui::BgraImage& before, const ui::BgraImage& after,
                              std::size_t max_rects = kMaxPictureChanges);

// What changed over two steps, `first` then `then`, in at most `max_rects` rectangles (a picture
// nobody took, replaced by a newer one): every pixel if either is.
PictureChanges changes_over_both(const PictureChanges& first, const PictureChanges& then,
                                 std::size_t max_rects = kMaxPictureChanges);

}  // namespace es::studio
