#pragma once
// A pass over a damaged rectangle (draw_passes.hpp) needs only the triangles that can shade a
// pixel in it. A command's clip rectangle is its window's, and a window's text, frames and plots
// are a few commands of thousands of triangles: drawn whole in each pass, every one of them is
// run through llvmpipe's vertex and triangle setup on the UI thread, pass after pass, to be
// culled against the scissor. PassTriangles hands the backend, for one pass, the triangles whose
// bounding boxes (widened to whole pixels) meet the rectangle, in their order: a triangle shades
// only pixels whose centres it covers, inside its box, so the pass's pixels are the same.
#include <imgui.h>

#include <cstddef>
#include <vector>

#include "ui/studio/frame_damage.hpp"

namespace es::studio {

class PassTriangles {
 public:
  // Takes the boxes of `frame`'s triangles: once a frame, before select().
  void measure(const ImDrawData& frame);
  // Rewrites `frame`'s index buffers and commands so that each command from `first` on (in draw
  // order over all the lists) draws its triangles that meet `rect`, clipped to it, and the
  // others nothing (an empty clip rectangle: the backend skips the command). A draw callback is
  // left as it is. Returns whether any triangle is left to draw.
  bool select(ImDrawData& frame, const PixelRect& rect, std::size_t first);
  // Puts `frame`'s own index buffers and commands back (after the last select()).
  void restore(ImDrawData& frame);

 private:
  void put_back_indices(ImDrawData& frame);
  // Every triangle's pixels (triangle_pixels), list after list; with a non-finite corner, all.
  std::vector<PixelRect> boxes_;
  std::vector<std::size_t> first_box_;       // per command: its first triangle's box
  std::vector<ImDrawCmd> own_commands_;      // per command, as ImGui made it
  std::vector<ImVector<ImDrawIdx>> picked_;  // per list: the pass's indices, or (swapped) its own
  bool swapped_ = false;
};

}  // namespace es::studio
