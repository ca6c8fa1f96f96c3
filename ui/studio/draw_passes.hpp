#pragma once
// Where an opaque picture covers a damaged rectangle, nothing drawn before it can show there.
// Under llvmpipe every layer ImGui draws under a picture is shaded on the CPU: the window's
// background, then the picture over it, and with a learner running the pictures are most of the
// pixels a frame redraws (the scene, the outcomes and the curves: over half of a 1280x720 window
// whenever they all arrive). RetainedFrame (retained_frame.hpp) splits each damaged rectangle
// into passes: where a cover lies, from the cover's command on and without clearing first (the
// cover writes every pixel); around it, everything. Where a cover shows its texture one texel
// to a pixel, RetainedFrame blits its texels instead of drawing its command.
//
// Why that is exact: ImGui blends each triangle over what is there (source alpha, one minus
// source alpha). A texel of alpha 1 under a vertex colour of alpha 1 replaces the pixel whatever
// it was, so a quad of such texels that covers a pixel's centre hides every triangle before it.
#include <imgui.h>

#include <cstddef>
#include <functional>
#include <vector>

#include "ui/studio/frame_damage.hpp"

namespace es::studio {

// A command that is one opaque quad: its index in draw order (over all the lists, the order
// RetainedFrame walks them) and the pixels whose centres it covers, within its clip rectangle;
// then its texture and where its corners lie, for a copy of its texels in place of shading them.
struct OpaqueCover {
  std::size_t command = 0;
  PixelRect rect;
  ImTextureID texture = nullptr;
  ImVec2 quad_min{}, quad_max{};  // the quad's corners (display pixels)
  bool whole_texture = false;     // texture coordinates (0, 0) at quad_min to (1, 1) at quad_max
  // Whether the quad shows a texture of `width` x `height` texels at its own size, texel (i, j)
  // on pixel (quad_min.x + i, quad_min.y + j) (row 0 at the top): then a copy of texels is the
  // same as shading them (nearest or linear, each pixel's centre falls on its texel's).
  bool one_texel_per_pixel(int width, int height) const;
};

// One pass: `rect` cleared (if `clear`) and drawn by the commands from `first` on. A pass over a
// cover says which (an index into the covers planned with), and its `first` is that cover's.
struct DrawPass {
  PixelRect rect;
  std::size_t first = 0;
  bool clear = true;
  std::ptrdiff_t cover = -1;
};

// The commands of `frame` that are covers: one axis-aligned quad (two triangles, ImGui::Image's
// shape) of a texture `opaque` vouches for (every texel of alpha 1), every vertex of alpha 1,
// clipped to a rectangle of whole pixels (as ImGui's windows are; a fractional one is left out,
// its scissor rounding is the backend's).
std::vector<OpaqueCover> find_covers(const ImDrawData& frame, const std::function<bool(ImTextureID)>& opaque);

// The passes that draw `damage` as drawing each rectangle whole would, skipping what `covers`
// hide. Each rectangle is split around the last cover (in draw order) that overlaps it, and what
// is left around it around the covers before that. A pass costs the rasteriser's calling thread
// the vertices of every command that reaches into it: a rectangle is split only around a cover
// that holds at least half of it (a picture that arrived, not a whole frame with three pictures
// in it: split, that was 23 ms a frame against 16 ms drawn in one pass), and at least
// kMinCoverArea pixels. At most kMaxPasses passes, or as many as `damage` has rectangles if more.
// Passes never overlap: `damage`'s rectangles that overlap are planned as their union. A pass over
// a cover does not clear; it draws what lies over the cover onto the texels copied before the
// passes, so a second pass over the same pixels drew that twice (a translucent box over the
// scene, where two of the scene's changed pieces overlapped: 704 pixels blended twice).
std::vector<DrawPass> plan_passes(const std::vector<PixelRect>& damage, const std::vector<OpaqueCover>& covers);

// `rects` with every two that overlap replaced by their union, until none overlap (none empty).
std::vector<PixelRect> without_overlaps(std::vector<PixelRect> rects);

inline constexpr std::int64_t kMinCoverArea = 4096;  // a pass costs a vertex upload of every list
inline constexpr std::size_t kMaxPasses = 24;

}  // namespace es::studio
