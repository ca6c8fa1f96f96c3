#include "ui/studio/retained_frame.hpp"

#include <imgui_impl_opengl3.h>

#include <algorithm>

#include "ui/gl/gl.hpp"
#include "ui/studio/view_canvas.hpp"

namespace es::studio {

namespace {

template <class F>
void each_command(ImDrawData& frame, F&& f) {
  for (int l = 0; l < frame.CmdListsCount; ++l) {
    for (ImDrawCmd& c : frame.CmdLists[l]->CmdBuffer) f(c);
  }
}

}  // namespace

bool RetainedFrame::draw(ImDrawData& frame, const ImVec4& clear) {
  const int w = static_cast<int>(frame.DisplaySize.x * frame.FramebufferScale.x);
  const int h = static_cast<int>(frame.DisplaySize.y * frame.FramebufferScale.y);
  if (w <= 0 || h <= 0) return false;  // minimised
  if (!kept_) {
    kept_ = std::make_unique<ui::FrameTarget>(w, h, 1);
    damage_.invalidate();
  } else if (w != kept_->width() || h != kept_->height()) {
    kept_->resize(w, h);
    damage_.invalidate();
  }
  if (redraw_all_ || ViewCanvas::in_place_redraws() != in_place_redraws_) damage_.invalidate();
  in_place_redraws_ = ViewCanvas::in_place_redraws();
  const std::vector<PixelRect> rects = damage_.compare(frame);
  std::int64_t shaded = 0;
  for (const PixelRect& r : rects) shaded += r.area();
  last_share_ = static_cast<double>(shaded) / (std::int64_t{w} * h);
  if (rects.empty()) return false;

  clips_.clear();
  each_command(frame, [&](const ImDrawCmd& c) { clips_.push_back(c.ClipRect); });
  // FrameDamage's rectangles are in display pixels; under a framebuffer scale other than 1 it
  // reports the whole display, which is the whole framebuffer. GL's rows count from the bottom.
  const bool scaled = frame.FramebufferScale.x != 1 || frame.FramebufferScale.y != 1;
  kept_->bind();
  glClearColor(clear.x, clear.y, clear.z, clear.w);
  glEnable(GL_SCISSOR_TEST);
  for (const PixelRect& r : rects) {
    const PixelRect px = scaled ? PixelRect{0, 0, w, h} : r.intersected({0, 0, w, h});
    glScissor(px.x0, h - px.y1, px.x1 - px.x0, px.y1 - px.y0);
    glClear(GL_COLOR_BUFFER_BIT);
    std::size_t k = 0;
    each_command(frame, [&](ImDrawCmd& c) {
      const ImVec4& own = clips_[k++];
      // An empty rectangle is skipped by the backend (no draw call at all).
      c.ClipRect = ImVec4(std::max(own.x, static_cast<float>(r.x0)), std::max(own.y, static_cast<float>(r.y0)),
                          std::min(own.z, static_cast<float>(r.x1)), std::min(own.w, static_cast<float>(r.y1)));
    });
    ImGui_ImplOpenGL3_RenderDrawData(&frame);
    glEnable(GL_SCISSOR_TEST);  // the backend restores the state it found (set above)
  }
  std::size_t k = 0;
  each_command(frame, [&](ImDrawCmd& c) { c.ClipRect = clips_[k++]; });
  glDisable(GL_SCISSOR_TEST);
  return true;
}

void RetainedFrame::present(unsigned target) const {
  if (!kept_) return;
  glDisable(GL_SCISSOR_TEST);  // a blit is scissored too
  glBindFramebuffer(GL_READ_FRAMEBUFFER, kept_->framebuffer());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  glBlitFramebuffer(0, 0, kept_->width(), kept_->height(), 0, 0, kept_->width(), kept_->height(), GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, target);
}

}  // namespace es::studio
