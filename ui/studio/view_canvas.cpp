#include "ui/studio/view_canvas.hpp"

#include <imgui.h>

#include <algorithm>

#include "ui/gl/gl.hpp"

namespace es::studio {

bool ViewCanvas::due(std::uint64_t view, std::uint64_t data, int w, int h, double now, double interval,
                     bool allow_data) const {
  if (!target_ || w != target_->width() || h != target_->height() || view != view_) return true;
  return allow_data && data != data_ && now - drawn_at_ >= std::max(interval, 3.0 * cost_);
}

void ViewCanvas::render(ui::DebugDraw& dd, const ui::DrawList& dl, int w, int h, std::uint64_t view, std::uint64_t data,
                        double now) {
  w = std::max(w, 16);
  h = std::max(h, 16);
  last_was_data_ = target_ && w == target_->width() && h == target_->height() && view == view_;
  if (!target_) {
    target_ = std::make_unique<ui::FrameTarget>(w, h, samples_);
  } else if (w != target_->width() || h != target_->height()) {
    target_->resize(w, h);
  }
  target_->begin(1, 1, 1, 1);
  dd.draw(dl, w, h);
  target_->resolve();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);  // the platform draws ImGui into the window next
  view_ = view;
  data_ = data;
  drawn_at_ = now;
}

void ViewCanvas::image() const {
  if (!target_) return;
  const auto id = reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(target_->texture()));
  ImGui::Image(id, ImVec2(static_cast<float>(target_->width()), static_cast<float>(target_->height())), ImVec2(0, 1),
               ImVec2(1, 0));
}

}  // namespace es::studio
