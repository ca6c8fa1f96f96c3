#pragma once
// The window's frame kept between frames: ImGui's draw data is drawn into a framebuffer of the
// window's size, only where FrameDamage finds the frame differs from the last (frame_damage.hpp
// says why that is exact), then copied whole into the window's back buffer. Under llvmpipe a
// copy of 1280x720 costs a fraction of shading it, and a frame with the mouse moving over the
// scene changes a few percent of the pixels.
#include <imgui.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "ui/gl/frame_target.hpp"
#include "ui/studio/frame_damage.hpp"

namespace es::studio {

// What the window shows where no panel is (the headless tests' window too).
inline const ImVec4 kWindowBackground(0.94f, 0.94f, 0.94f, 1.0f);

class RetainedFrame {
 public:
  // With `redraw_all` every frame is drawn whole (--full-redraw: the reference the benchmark and
  // the tests compare with).
  explicit RetainedFrame(bool redraw_all = false) : redraw_all_(redraw_all) {}
  // Draws `frame` (ImGui::GetDrawData() after ImGui::Render()) into the kept framebuffer: each
  // damaged rectangle cleared to `clear`, then the commands that reach into it, clipped to it.
  // Needs a current GL context and ImGui's OpenGL3 backend initialised. False if nothing changed.
  bool draw(ImDrawData& frame, const ImVec4& clear);
  // Copies the kept frame into framebuffer `target` (0: the window's back buffer), which is
  // left bound.
  void present(unsigned target) const;
  // The share of the frame's pixels the last draw() shaded (1 for a whole frame). A frame after
  // a canvas redrew its texture in place (ViewCanvas::in_place_redraws) is drawn whole.
  double last_share() const { return last_share_; }

 private:
  bool redraw_all_;
  FrameDamage damage_;
  std::unique_ptr<ui::FrameTarget> kept_;
  std::uint64_t in_place_redraws_ = 0;
  std::vector<ImVec4> clips_;  // the commands' own clip rectangles, restored after drawing
  double last_share_ = 1.0;
};

}  // namespace es::studio
