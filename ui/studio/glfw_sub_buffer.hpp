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

namespace es::studio {

class SubBufferPresenter {
 public:
  // For the context current on this thread (a GLFW window's, loaded with glad), if its GLX has
  // GLX_MESA_copy_sub_buffer and its renderer is a software one; else none.
  static std::optional<SubBufferPresenter> for_current_context();
  // Copies `rects` (pixels, row 0 at the top) of the back buffer of height `height` to the screen.
  void copy(const std::vector<PixelRect>& rects, int height) const;

 private:
  using CopySubBuffer = void (*)(void* display, unsigned long drawable, int x, int y, int width, int height);
  CopySubBuffer copy_ = nullptr;
  void* display_ = nullptr;
  unsigned long drawable_ = 0;
};

}  // namespace es::studio
