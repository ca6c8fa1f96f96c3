#pragma once
// Presents the window by copying the rectangles a frame changed from its back buffer to the
// screen (GLX_MESA_copy_sub_buffer), where the back buffer is then the frame kept between frames
// (RetainedFrame with KeptIn::window_back_buffer). Nothing swaps the back buffer, so it keeps
// what was drawn into it (the extension copies and leaves it alone).
//
// Why: under llvmpipe a swap presents the whole back buffer, and the frame kept in a framebuffer
// of its own had first to be copied into it. That copy is a shaded 1280x720 quad on the CPU
// (the framebuffer's rows run the other way), measured with glFinish at 3.4 ms median, 4.2 ms
// p95 on the 2-core machine, in every frame that presents anything: most of a paused window's
// cost and a third of a learning one's.
//
// Only for a software rasteriser (llvmpipe, softpipe), where that copy is costly: a GPU's driver
// copies a frame in microseconds and its swap keeps vsync, which a copy to the front does not.
#include <optional>
#include <vector>

#include "ui/studio/frame_damage.hpp"

struct GLFWwindow;

namespace es::studio {

class SubBufferPresenter {
 public:
  // For `window`, whose context is current on this thread (loaded with glad), if its GLX has
  // GLX_MESA_copy_sub_buffer and its renderer is a software one; else none.
  static std::optional<SubBufferPresenter> for_window(GLFWwindow* window);
  // Called each frame before drawing with the framebuffer's size. Mesa learns a window's new
  // size when it is swapped (drisw re-reads the drawable's geometry after a swap only): without
  // one the back buffer keeps its old size and the frame lands rows off (20 px after 1280x720 ->
  // 1200x700). So a new size is swapped once (the last frame shown once more); true then: the
  // frame, drawn whole at the new size, is to be copied whole. A minimised window's zero size is
  // not taken for the back buffer's.
  bool follow_size(int width, int height);
  // Copies `rects` (pixels, row 0 at the top) of the back buffer of height `height` to the screen,
  // neighbours merged where one copy costs less than two (rects_to_copy).
  void copy(const std::vector<PixelRect>& rects, int height) const;

 private:
  using CopySubBuffer = void (*)(void* display, unsigned long drawable, int x, int y, int width, int height);
  GLFWwindow* window_ = nullptr;
  CopySubBuffer copy_ = nullptr;
  void* display_ = nullptr;
  unsigned long drawable_ = 0;
  int width_ = 0, height_ = 0;  // the back buffer's, as Mesa knows it
};

}  // namespace es::studio
