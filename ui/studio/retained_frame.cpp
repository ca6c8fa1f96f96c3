#include "ui/studio/retained_frame.hpp"

#include <imgui_impl_opengl3.h>

#include <optional>

#include "ui/gl/gl.hpp"
#include "ui/studio/draw_passes.hpp"
#include "ui/studio/picture_changes.hpp"
#include "ui/studio/view_canvas.hpp"

namespace es::studio {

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
      // (A first size: invalidated above.) ImGui draws without depth: see ui::Depth.
      kept_ = std::make_unique<ui::FrameTarget>(w, h, 1, ui::Depth::colour_only);
    } else if (w != kept_->width() || h != kept_->height()) {
      kept_->resize(w, h);
    }
  }
  if (redraw_all_ || ViewCanvas::in_place_redraws() != in_place_redraws_) damage_.invalidate();
  in_place_redraws_ = ViewCanvas::in_place_redraws();
  std::vector<PixelRect>& rects = damage_rects_;
  rects = damage_.compare(frame);
  // And where a picture changed under its texture's name, which the lists cannot show. Those
  // rectangles come on top of the lists' own: merged into them, a picture's pieces made the
  // lists' rectangles larger (the samples table's two columns one rectangle: 0.92 against 0.69
  // ms of rasteriser time, table tennis), where a piece of an opaque picture is a copy of its
  // texels.
  for (const PixelRect& r : ViewCanvas::take_changed_pixels()) {
    add_merging(rects, r.intersected({0, 0, w, h}), FrameDamage::kMaxRects + kMaxPictureChanges);
  }
  // FrameDamage's rectangles are in display pixels; under a framebuffer scale other than 1 it
  // reports the whole display, which is the whole framebuffer. GL's rows count from the bottom.
  const bool scaled = frame.FramebufferScale.x != 1 || frame.FramebufferScale.y != 1;
  if (scaled && !rects.empty()) rects.assign(1, PixelRect{0, 0, w, h});
  std::int64_t shaded = 0;
  for (const PixelRect& r : rects) shaded += r.area();
  last_share_ = static_cast<double>(shaded) / (std::int64_t{w} * h);
  last_covered_share_ = 0.0;
  last_copied_share_ = 0.0;
  if (rects.empty()) return false;

  triangles_.measure(frame);
  // (The covers are in display pixels too.)
  const std::vector<OpaqueCover> covers =
      scaled ? std::vector<OpaqueCover>{} : find_covers(frame, ViewCanvas::shows_opaque);
  std::vector<DrawPass> passes = plan_passes(rects, covers);
  for (DrawPass& pass : passes) pass.rect = pass.rect.intersected({0, 0, w, h});
  std::int64_t covered = 0, copied = 0;
  for (const DrawPass& pass : passes) covered += pass.cover >= 0 ? pass.rect.area() : 0;
  last_covered_share_ = static_cast<double>(covered) / (std::int64_t{w} * h);
  const GLuint target = kept_ ? kept_->framebuffer() : 0;
  if (kept_) {
    kept_->bind();
  } else {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, w, h);
  }
  // Where a cover shows its texture one texel to a pixel, its part of the pass is a blit of
  // texels (nearest, no blending) instead of ImGui's textured quad, which under llvmpipe blends
  // each pixel over what is there, reading it first; the same bytes, as the cover is opaque. The
  // pass then draws only what lies over the picture, if anything does.
  glDisable(GL_SCISSOR_TEST);  // a blit is scissored too
  std::vector<std::size_t> first_drawn(passes.size());
  for (std::size_t i = 0; i < passes.size(); ++i) {
    const DrawPass& pass = passes[i];
    first_drawn[i] = pass.first;
    if (pass.cover < 0) continue;
    const OpaqueCover& cover = covers[static_cast<std::size_t>(pass.cover)];
    const std::optional<ViewCanvas::CopySource> source = ViewCanvas::copy_source(cover.texture);
    const PixelRect& r = pass.rect;
    if (r.empty() || !source || !cover.one_texel_per_pixel(source->width, source->height)) continue;
    const int tx = r.x0 - static_cast<int>(cover.quad_min.x), ty = r.y0 - static_cast<int>(cover.quad_min.y);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, source->framebuffer);
    // The texture's row 0 is the picture's top, the framebuffer's GL row 0 its bottom.
    glBlitFramebuffer(tx, ty, tx + r.x1 - r.x0, ty + r.y1 - r.y0, r.x0, h - r.y0, r.x1, h - r.y1, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    first_drawn[i] = pass.first + 1;
    copied += r.area();
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, target);
  last_copied_share_ = static_cast<double>(copied) / (std::int64_t{w} * h);
  glClearColor(clear.x, clear.y, clear.z, clear.w);
  glEnable(GL_SCISSOR_TEST);
  for (std::size_t i = 0; i < passes.size(); ++i) {
    const DrawPass& pass = passes[i];
    const PixelRect& r = pass.rect;
    if (r.empty()) continue;
    // Only what can shade a pixel here: no draw call for the commands a cover hides (or a blit
    // drew) and those with no triangle in the pass.
    const bool any = triangles_.select(frame, r, first_drawn[i]);
    // A copied picture with nothing over it needs no pass (each uploads every list's vertices).
    if (!pass.clear && !any) continue;
    glScissor(r.x0, h - r.y1, r.x1 - r.x0, r.y1 - r.y0);
    if (pass.clear) glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(&frame);
    glEnable(GL_SCISSOR_TEST);  // the backend restores the state it found (set above)
  }
  triangles_.restore(frame);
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
