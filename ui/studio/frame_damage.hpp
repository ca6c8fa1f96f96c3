#pragma once
// Which pixels of the window a frame changes. Under llvmpipe every pixel ImGui draws is shaded
// on the CPU: a whole 1280x720 frame took 13-14 ms of rasteriser time on this project's 2-core
// machine (perf, the paused window with the mouse moving), and at 60 frames a second that was
// most of a core taken from the learner. Most frames change a few small places: a number in the
// status lines, a hovered button, a picture that arrived. FrameDamage compares a frame's draw
// lists with the last frame's; RetainedFrame (retained_frame.hpp) then redraws only those
// places into a framebuffer it keeps between frames.
//
// Why the rectangles are exact: a pixel's colour is the blend, in draw order, of the triangles
// covering it, each clipped to its command's rectangle and sampling its texture. Within one
// list the triangles (their three vertices, clip rectangle and texture) of the two frames are
// paired, in order, each with an equal one: a pixel covered only by paired triangles (and by
// the other lists, unchanged) is covered by the same triangles in the same order, so it is
// unchanged. The triangles left unpaired, old and new, give the damage: their bounding boxes
// within their clip rectangles. Pairing the common prefix and suffix alone made one damaged
// span of everything between two changes of a list: a window's status lines changed at its top
// and its bottom redrew every widget between them (a learning window's controls, 86k pixels of
// text and frames, where the glyphs that changed were under 10k).
// A texture rewritten under the same name is the one change the lists cannot show; whoever does
// that calls invalidate().
#include <imgui.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace es::studio {

// Pixels [x0, x1) x [y0, y1) of the display, row 0 at the top (ImGui's coordinates).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  std::int64_t area() const { return empty() ? 0 : std::int64_t{x1 - x0} * (y1 - y0); }
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
  PixelRect united(const PixelRect& o) const;
  PixelRect intersected(const PixelRect& o) const;
  bool operator==(const PixelRect&) const = default;
};

// Two of a list of rectangles, i < j, and the pixels their union adds over their own areas
// (negative where they overlap by more than it adds).
struct RectPair {
  std::size_t i = 0, j = 1;
  std::int64_t added = 0;
};
// The pair of `rects` (at least two) whose union adds the fewest pixels; merge_pair() puts the union
// in place of the two.
RectPair cheapest_pair(const std::vector<PixelRect>& rects);
void merge_pair(std::vector<PixelRect>& rects, const RectPair& pair);
// Adds `r` (if not empty, nor inside one of `rects`), then merges the cheapest pair while there
// are more than `max_rects`.
void add_merging(std::vector<PixelRect>& rects, const PixelRect& r, std::size_t max_rects);

// The pixels a triangle with corners `a`, `b`, `c` can shade: a pixel is drawn when its centre is
// inside, so within [floor(min), ceil(max)) of its corners (clamped to +-1e6 so that huge values
// cannot overflow an int; a NaN coordinate counts as 0, callers that care test first).
PixelRect triangle_pixels(const ImVec2& a, const ImVec2& b, const ImVec2& c);

class FrameDamage {
 public:
  // At most this many rectangles: more are merged (the pair whose union adds the fewest pixels).
  static constexpr int kMaxRects = 6;
  // After a change, how far on (triangles, in either frame) a list is searched for where it
  // agrees again, over how many triangles in a row, and how many places may be tried per
  // triangle of what changed before the rest is taken as changed (the cost's bound).
  static constexpr std::size_t kResyncReach = 64, kResyncRun = 4, kResyncBudget = 4;
  // The rectangles (disjoint or not, none empty) holding every pixel of `frame` that may differ
  // from the last frame compared; the whole display on the first call, after invalidate(), when
  // the display size or the list order changes (a window opened, closed or raised), or when a
  // list holds a draw callback (it may draw anything).
  std::vector<PixelRect> compare(const ImDrawData& frame);
  void invalidate() { valid_ = false; }
  // Places tried by the last compare's search for where a changed list agrees again (its cost).
  std::size_t last_resync_checks() const { return resync_checks_; }

 private:
  // One triangle as it is drawn: what two frames must share for its pixels to be the same.
  struct Triangle {
    ImDrawVert v[3];
    ImVec4 clip;
    ImTextureID texture;
  };
  struct List {
    const ImDrawList* owner = nullptr;
    std::vector<Triangle> triangles;
  };
  static bool flatten(const ImDrawList& list, std::vector<Triangle>& out);
  static bool same_triangle(const Triangle& p, const Triangle& q);
  void add(std::vector<PixelRect>& rects, const Triangle& t) const;
  // Adds the triangles of one list that differ between its last frame `a` and this one `b`.
  void add_changed(std::vector<PixelRect>& rects, const std::vector<Triangle>& a, const std::vector<Triangle>& b);

  std::vector<List> last_, next_;
  int width_ = 0, height_ = 0;
  bool valid_ = false;
  std::size_t resync_checks_ = 0;
};

}  // namespace es::studio
