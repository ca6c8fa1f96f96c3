#pragma once
// The window's frame kept between frames: ImGui's draw data is drawn only where FrameDamage finds
// the frame differs from the last (frame_damage.hpp says why that is exact), skipping what an
// opaque picture hides (draw_passes.hpp), blitting a picture shown at its own size, each pass
// given only the triangles that meet it (pass_triangles.hpp). It is drawn into a framebuffer of
// the window's size then copied whole into the back buffer, or into the back buffer itself
// where the platform copies the changed rectangles to the screen (KeptIn). Under llvmpipe every
// pixel shaded is CPU time, and a frame with the mouse moving over the scene changes a few
// percent of them.
#include <imgui.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "ui/gl/frame_target.hpp"
#include "ui/studio/frame_damage.hpp"
#include "ui/studio/pass_triangles.hpp"

namespace es::studio {

// What the window shows where no panel is (the headless tests' window too).
inline const ImVec4 kWindowBackground(0.94f, 0.94f, 0.94f, 1.0f);

// Where the frame is kept between frames: a framebuffer of RetainedFrame's own, copied whole into
// the window's back buffer by present() (what any GL platform allows), or the window's back
// buffer itself, where nothing swaps it and the platform copies the damaged rectangles to the
// screen (GLX_MESA_copy_sub_buffer, ui/studio/glfw_sub_buffer.hpp: the copy of 1280x720 is gone).
enum class KeptIn { own_framebuffer, window_back_buffer };

class RetainedFrame {
 public:
  // With `redraw_all` every frame is drawn whole (--full-redraw: the reference the benchmark and
  // the tests compare with).
  explicit RetainedFrame(bool redraw_all = false, KeptIn kept_in = KeptIn::own_framebuffer)
      : redraw_all_(redraw_all), kept_in_(kept_in) {}
  // Draws `frame` (ImGui::GetDrawData() after ImGui::Render()) into the kept framebuffer: each
  // damaged rectangle cleared to `clear`, then the commands that reach into it, clipped to it.
  // Needs a current GL context and ImGui's OpenGL3 backend initialised. False if nothing changed.
  bool draw(ImDrawData& frame, const ImVec4& clear);
  // Copies the kept frame into framebuffer `target` (0: the window's back buffer), which is
  // left bound. Nothing to do where the frame is kept in the window's back buffer.
  void present(unsigned target) const;
  // The rectangles the last draw() redrew (framebuffer pixels, row 0 at the top; the display's
  // at a framebuffer scale of 1): what changed on the screen.
  const std::vector<PixelRect>& damage() const { return damage_rects_; }
  // The share of the frame's pixels the last draw() shaded (1 for a whole frame). A frame after
  // a canvas redrew its texture in place (ViewCanvas::in_place_redraws) is drawn whole.
  double last_share() const { return last_share_; }
  // The share of the frame's pixels the last draw() drew from an opaque picture on, skipping
  // what it hides (draw_passes.hpp).
  double last_covered_share() const { return last_covered_share_; }
  // The share of the frame's pixels the last draw() copied from a picture's texture instead of
  // shading them (ViewCanvas::copy_source).
  double last_copied_share() const { return last_copied_share_; }

 private:
  bool redraw_all_;
  KeptIn kept_in_;
  FrameDamage damage_;
  std::vector<PixelRect> damage_rects_;
  std::unique_ptr<ui::FrameTarget> kept_;  // KeptIn::own_framebuffer
  int width_ = 0, height_ = 0;
  std::uint64_t in_place_redraws_ = 0;
  PassTriangles triangles_;  // each pass's triangles, ImGui's own put back after the last
  double last_share_ = 1.0;
  double last_covered_share_ = 0.0;
  double last_copied_share_ = 0.0;
};

}  // namespace es::studio
