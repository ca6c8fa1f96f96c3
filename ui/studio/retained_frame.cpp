#include "ui/studio/retained_frame.hpp"

#include <imgui_impl_opengl3.h>

#include <algorithm>

#include "ui/gl/gl.hpp"
#include "ui/studio/draw_passes.hpp"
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
  damage_rects_.clear();
  if (w <= 0 || h <= 0) return false;                     // minimised
  if (w != width_ || h != height_) damage_.invalidate();  // a new back buffer holds nothing yet
  width_ = w;
  height_ = h;
  if (kept_in_ == KeptIn::own_framebuffer) {
    if (!kept_) {
      kept_ = std::make_unique<ui::FrameTarget>(w, h, 1);  // (a first size: invalidated above)
    } else if (w != kept_->width() || h != kept_->height()) {
      kept_->resize(w, h);
    }
  }
  if (redraw_all_ || ViewCanvas::in_place_redraws() != in_place_redraws_) damage_.invalidate();
  in_place_redraws_ = ViewCanvas::in_place_redraws();
  std::vector<PixelRect>& rects = damage_rects_;
  rects = damage_.compare(frame);
  // FrameDamage's rectangles are in display pixels; under a framebuffer scale other than 1 it
  // reports the whole display, which is the whole framebuffer. GL's rows count from the bottom.
  const bool scaled = frame.FramebufferScale.x != 1 || frame.FramebufferScale.y != 1;
  if (scaled && !rects.empty()) rects.assign(1, PixelRect{0, 0, w, h});
  std::int64_t shaded = 0;
  for (const PixelRect& r : rects) shaded += r.area();
  last_share_ = static_cast<double>(shaded) / (std::int64_t{w} * h);
  last_covered_share_ = 0.0;
  if (rects.empty()) return false;

  clips_.clear();
  each_command(frame, [&](const ImDrawCmd& c) { clips_.push_back(c.ClipRect); });
  // (The covers are in display pixels too.)
  const std::vector<DrawPass> passes =
      plan_passes(rects, scaled ? std::vector<OpaqueCover>{} : find_covers(frame, ViewCanvas::shows_opaque));
  std::int64_t covered = 0;
  for (const DrawPass& pass : passes) covered += pass.first > 0 ? pass.rect.area() : 0;
  last_covered_share_ = static_cast<double>(covered) / (std::int64_t{w} * h);
  if (kept_) {
    kept_->bind();
  } else {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, w, h);
  }
  glClearColor(clear.x, clear.y, clear.z, clear.w);
  glEnable(GL_SCISSOR_TEST);
  for (const DrawPass& pass : passes) {
    const PixelRect r = pass.rect.intersected({0, 0, w, h});
    if (r.empty()) continue;
    glScissor(r.x0, h - r.y1, r.x1 - r.x0, r.y1 - r.y0);
    if (pass.clear) glClear(GL_COLOR_BUFFER_BIT);
    std::size_t k = 0;
    each_command(frame, [&](ImDrawCmd& c) {
      const ImVec4& own = clips_[k];
      // An empty rectangle is skipped by the backend (no draw call at all): the commands a
      // cover hides, and those outside the pass.
      c.ClipRect = k++ < pass.first
                       ? ImVec4(0, 0, 0, 0)
                       : ImVec4(std::max(own.x, static_cast<float>(r.x0)), std::max(own.y, static_cast<float>(r.y0)),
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
  if (!kept_) return;          // none yet, or kept in the window's back buffer
  glDisable(GL_SCISSOR_TEST);  // a blit is scissored too
  glBindFramebuffer(GL_READ_FRAMEBUFFER, kept_->framebuffer());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  glBlitFramebuffer(0, 0, kept_->width(), kept_->height(), 0, 0, kept_->width(), kept_->height(), GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, target);
}

}  // namespace es::studio
