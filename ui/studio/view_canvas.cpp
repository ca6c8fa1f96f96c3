#include "ui/studio/view_canvas.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ui/gl/gl.hpp"
#include "ui/studio/picture_changes.hpp"
#include "ui/studio/picture_thread.hpp"
#include "ui/studio/picture_turns.hpp"

namespace es::studio {

namespace {

// The canvases alive, for shows_opaque (UI thread only).
std::vector<const ViewCanvas*>& live_canvases() {
  static std::vector<const ViewCanvas*> canvases;
  return canvases;
}

// At most one new picture a frame in the window, canvases in turn (UI thread only).
PictureTurns& picture_turns() {
  static PictureTurns turns;
  return turns;
}

// What the canvases' uploads changed on the screen since RetainedFrame last asked (UI thread only).
std::vector<PixelRect>& changed_on_screen() {
  static std::vector<PixelRect> rects;
  return rects;
}

ImTextureID texture_id(unsigned texture) {
  return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture));
}

}  // namespace

ViewCanvas::ViewCanvas(int samples) : samples_(samples) {
  live_canvases().push_back(this);
}

const ViewCanvas::Uploaded* ViewCanvas::uploaded(ImTextureID texture) {
  for (const ViewCanvas* c : live_canvases()) {
    if (c->uploaded_.texture && texture_id(c->uploaded_.texture) == texture) return &c->uploaded_;
  }
  return nullptr;
}

bool ViewCanvas::shows_opaque(ImTextureID texture) {
  for (const ViewCanvas* c : live_canvases()) {
    if (c->target_ && texture_id(c->target_->texture()) == texture) return true;
  }
  const Uploaded* u = uploaded(texture);
  return u && u->opaque;
}

std::optional<ViewCanvas::CopySource> ViewCanvas::copy_source(ImTextureID texture) {
  const Uploaded* u = uploaded(texture);
  if (!u || !u->opaque || !u->framebuffer) return std::nullopt;
  return CopySource{u->framebuffer, u->width, u->height};
}

std::vector<PixelRect> ViewCanvas::take_changed_pixels() {
  std::vector<PixelRect> rects;
  rects.swap(changed_on_screen());
  return rects;
}

bool ViewCanvas::textures_hold_their_pictures() {
  for (const ViewCanvas* c : live_canvases()) {
    const Uploaded& u = c->uploaded_;
    if (!u.texture || c->target_) continue;
    std::vector<std::uint8_t> texels(std::size_t{4} * static_cast<std::size_t>(u.width) * u.height);
    glBindTexture(GL_TEXTURE_2D, u.texture);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_BGRA, GL_UNSIGNED_BYTE, texels.data());
    if (c->shown_.width != u.width || c->shown_.height != u.height || texels != c->shown_.bgra) return false;
  }
  return true;
}

ViewCanvas::~ViewCanvas() {
  std::erase(live_canvases(), this);
  picture_turns().forget(this);
  if (uploaded_.framebuffer) glDeleteFramebuffers(1, &uploaded_.framebuffer);
  if (uploaded_.texture) glDeleteTextures(1, &uploaded_.texture);
}

bool ViewCanvas::threaded() const {
  return pictures_ && !pictures_->has_failed();
}

bool ViewCanvas::due(std::uint64_t view, std::uint64_t data, int w, int h, double now, double interval,
                     bool allow_data) const {
  // (A picture thread that stopped on an error leaves jobs undrawn: draw here what is missing.)
  if (asked_w_ == 0 || (!threaded() && !target_) || w != asked_w_ || h != asked_h_ || view != view_) return true;
  return allow_data && data != data_ && now - drawn_at_ >= std::max(interval, 3.0 * std::max(cost_, thread_cost_));
}

void ViewCanvas::note_redraw(int& w, int& h, std::uint64_t view, std::uint64_t data, double now) {
  w = std::max(w, 16);
  h = std::max(h, 16);
  last_was_data_ = asked_w_ != 0 && w == asked_w_ && h == asked_h_ && view == view_;
  asked_w_ = w;
  asked_h_ = h;
  view_ = view;
  data_ = data;
  drawn_at_ = now;
}

void ViewCanvas::render_later(ui::DebugDraw& dd, std::function<ui::DrawList()> build, int w, int h, std::uint64_t view,
                              std::uint64_t data, double now) {
  if (!threaded()) {
    render(dd, build(), w, h, view, data, now);
    return;
  }
  note_redraw(w, h, view, data, now);
  pictures_->submit(this, std::move(build), w, h);
}

void ViewCanvas::render(ui::DebugDraw& dd, const ui::DrawList& dl, int w, int h, std::uint64_t view, std::uint64_t data,
                        double now) {
  note_redraw(w, h, view, data, now);
  if (threaded()) {
    pictures_->submit(
        this, [dl] { return dl; }, w, h);
    return;
  }
  if (!target_) {
    target_ = std::make_unique<ui::FrameTarget>(w, h, samples_);
  } else if (w != target_->width() || h != target_->height()) {
    target_->resize(w, h);
  }
  ++in_place_redraws_;
  target_->begin(1, 1, 1, 1);
  dd.draw(dl, w, h);
  target_->resolve();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);  // the platform draws ImGui into the window next
}

void ViewCanvas::take_finished() {
  // At most one picture a frame for a canvas, however many times a frame draws it: each image()
  // of it in a frame shows the same texture, and its changes are placed on the screen once.
  const int frame = ImGui::GetFrameCount();
  if (!pictures_ || taken_frame_ == frame) return;
  if (std::optional<PictureThread::Picture> newer = pictures_->take(this)) {
    // The one waiting is never shown: the newer one's changes must cover its changes too.
    if (pending_) newer->changed = changes_over_both(pending_->changed, newer->changed);
    pending_ = std::move(newer);
  }
  if (!pending_) return;
  if (!picture_turns().take_turn(this, frame)) return;  // shown from its last version meanwhile
  PictureThread::Picture p = std::move(*pending_);
  pending_.reset();
  taken_frame_ = frame;
  thread_cost_ = p.seconds;
  upload(p);
  shown_ = std::move(p.image);
}

void ViewCanvas::upload(const PictureThread::Picture& p) {
  // One texture, written in place where the picture changed (picture_changes.hpp): a new
  // picture of the scene changes 3-9% of its pixels, and only those are uploaded, copied into
  // the kept frame and then to the screen. (Two textures used in turn, so that an upload never
  // wrote the one the last frame showed, made every picture a new texture name in the draw
  // lists: all of it damage.) Under llvmpipe the last frame is done with the texture when the
  // next begins: its present waits for the rasteriser.
  Uploaded& u = uploaded_;
  const bool same_size = u.texture && u.width == p.image.width && u.height == p.image.height;
  if (same_size && p.changed.none()) {
    u.opaque = p.opaque;
    return;  // the same picture
  }
  const bool in_place = same_size && !p.changed.every_pixel;
  if (!u.texture) glGenTextures(1, &u.texture);
  glBindTexture(GL_TEXTURE_2D, u.texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // The picture's bytes are B, G, R, A, and the texture is made with an unsized internal format
  // from bytes in that order, which lets the driver store it as given (Mesa does): in the order
  // of the window's buffer under X11. Its blit into the window (retained_frame.cpp) is done by
  // llvmpipe on this thread before the call returns: from an RGBA8 texture filled with R, G,
  // B, A bytes, the passes of a frame with a new picture took 0.53 ms on this thread, now 0.14
  // (table tennis, 1280 x 720); the idle learning window's median frame is 1.95-2.25 against
  // 2.44-2.81 ms on each task, its p95 0.26-0.81 ms lower. Sampled by ImGui's quad, either
  // storage gives the same colours.
  if (in_place) {
    glPixelStorei(GL_UNPACK_ROW_LENGTH, u.width);
    for (const PixelRect& r : p.changed.rects) {
      glPixelStorei(GL_UNPACK_SKIP_PIXELS, r.x0);
      glPixelStorei(GL_UNPACK_SKIP_ROWS, r.y0);
      glTexSubImage2D(GL_TEXTURE_2D, 0, r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, GL_BGRA, GL_UNSIGNED_BYTE,
                      p.image.bgra.data());
    }
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    partial_uploads_.fetch_add(1, std::memory_order_relaxed);
    uploaded_changes_ = p.changed;
  } else if (same_size) {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, u.width, u.height, GL_BGRA, GL_UNSIGNED_BYTE, p.image.bgra.data());
    uploaded_changes_ = PictureChanges{};
  } else {
    u.width = p.image.width;
    u.height = p.image.height;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, u.width, u.height, 0, GL_BGRA, GL_UNSIGNED_BYTE, p.image.bgra.data());
    // Shown at its pixel size: nearest sampling gives the same pixels as linear, for less.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    if (!u.framebuffer) glGenFramebuffers(1, &u.framebuffer);
    // Bound for reading only, and the binding put back: the window's framebuffer is drawn next.
    GLint read = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, u.framebuffer);
    glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, u.texture, 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read));
    uploaded_changes_ = PictureChanges{};
  }
  u.opaque = p.opaque;
}

void ViewCanvas::image(int width, int height) {
  take_finished();
  if (!target_ && shown_.width == 0) {  // nothing finished yet: keep the layout
    ImGui::Dummy(
        ImVec2(static_cast<float>(width > 0 ? width : asked_w_), static_cast<float>(height > 0 ? height : asked_h_)));
    return;
  }
  const float w = static_cast<float>(width > 0 ? width : this->width());
  const float h = static_cast<float>(height > 0 ? height : this->height());
  if (target_ && !threaded()) {
    // GL's rows start at the bottom.
    ImGui::Image(texture_id(target_->texture()), ImVec2(w, h), ImVec2(0, 1), ImVec2(1, 0));
  } else {
    ImGui::Image(texture_id(uploaded_.texture), ImVec2(w, h));  // its image is top row first
    place_changes(w, h);
  }
}

void ViewCanvas::place_changes(float w, float h) {
  if (uploaded_changes_.none()) return;
  // Where the image just drawn shows the texels that changed: one texel to a pixel at its own
  // size (a margin of a pixel where its corner is not on a pixel's), else all of it.
  const ImVec2 at = ImGui::GetItemRectMin();
  const int x = static_cast<int>(std::floor(at.x)), y = static_cast<int>(std::floor(at.y));
  const PixelRect all{x, y, static_cast<int>(std::ceil(at.x + w)), static_cast<int>(std::ceil(at.y + h))};
  const bool own_size = w == static_cast<float>(uploaded_.width) && h == static_cast<float>(uploaded_.height);
  std::vector<PixelRect>& on_screen = changed_on_screen();
  if (uploaded_changes_.every_pixel || !own_size) {
    add_merging(on_screen, all, kMaxPictureChanges);
  } else {
    const int margin = at.x == static_cast<float>(x) && at.y == static_cast<float>(y) ? 0 : 1;
    for (const PixelRect& r : uploaded_changes_.rects) {
      const PixelRect moved{x + r.x0 - margin, y + r.y0 - margin, x + r.x1 + margin, y + r.y1 + margin};
      add_merging(on_screen, moved.intersected(all), kMaxPictureChanges);
    }
  }
  uploaded_changes_ = PictureChanges{false, {}};
}

ui::Image ViewCanvas::read_pixels() const {
  return target_ && !threaded() ? target_->read_pixels() : ui::to_rgba(shown_);
}

int ViewCanvas::width() const {
  return target_ && !threaded() ? target_->width() : shown_.width;
}

int ViewCanvas::height() const {
  return target_ && !threaded() ? target_->height() : shown_.height;
}

}  // namespace es::studio
