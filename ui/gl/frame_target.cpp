#include "ui/gl/frame_target.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "ui/gl/gl.hpp"

namespace es::ui {

FrameTarget::FrameTarget(int width, int height, int samples, Depth depth)
    : width_(width), height_(height), depth_(depth) {
  if (width <= 0 || height <= 0) throw std::runtime_error("frame target needs a positive size");
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(samples, 1, std::max(1, static_cast<int>(max_samples)));
  create();
}

FrameTarget::~FrameTarget() {
  destroy();
}

void FrameTarget::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  if (width <= 0 || height <= 0) throw std::runtime_error("frame target needs a positive size");
  destroy();
  width_ = width;
  height_ = height;
  create();
}

void FrameTarget::create() {
  glGenTextures(1, &resolve_texture_);
  glBindTexture(GL_TEXTURE_2D, resolve_texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  // Pictures are shown at their pixel size: nearest sampling gives the same pixels as linear
  // and is cheaper for a software rasteriser that draws them in every window frame.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glGenFramebuffers(1, &resolve_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, resolve_texture_, 0);

  if (samples_ > 1) {
    glGenRenderbuffers(1, &msaa_color_);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_color_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width_, height_);
    glGenFramebuffers(1, &msaa_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_);
  }
  // Depth storage (if any) goes with the framebuffer bound now, the one drawn into. Without
  // multisampling that is the texture's: no resolve blit (it costs as much as a whole 2-D figure
  // on llvmpipe), the shaders antialias lines, points and text.
  if (depth_ == Depth::with_depth) {
    glGenRenderbuffers(1, &msaa_depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth_);
    if (samples_ > 1) {
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH24_STENCIL8, width_, height_);
    } else {
      glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width_, height_);
    }
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_);
  }
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("framebuffer incomplete (" + std::to_string(samples_) + " samples)");
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void FrameTarget::destroy() {
  if (msaa_fbo_) glDeleteFramebuffers(1, &msaa_fbo_);
  if (resolve_fbo_) glDeleteFramebuffers(1, &resolve_fbo_);
  if (msaa_color_) glDeleteRenderbuffers(1, &msaa_color_);
  if (msaa_depth_) glDeleteRenderbuffers(1, &msaa_depth_);
  if (resolve_texture_) glDeleteTextures(1, &resolve_texture_);
  msaa_fbo_ = resolve_fbo_ = msaa_color_ = msaa_depth_ = resolve_texture_ = 0;
}

void FrameTarget::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? msaa_fbo_ : resolve_fbo_);
  glViewport(0, 0, width_, height_);
}

void FrameTarget::begin(float r, float g, float b, float a) {
  bind();
  glDisable(GL_SCISSOR_TEST);
  glClearColor(r, g, b, a);
  glClearDepth(1.0);
  glClear(depth_ == Depth::with_depth ? GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT : GL_COLOR_BUFFER_BIT);
}

void FrameTarget::resolve() {
  if (samples_ <= 1) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return;
  }
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void FrameTarget::read_rows(unsigned format, std::vector<std::uint8_t>& bytes) const {
  bytes.resize(static_cast<std::size_t>(width_) * height_ * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, format, GL_UNSIGNED_BYTE, bytes.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  // GL's rows start at the bottom; flip in place.
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < height_ / 2; ++y) {
    std::uint8_t* a = &bytes[static_cast<std::size_t>(y) * row];
    std::uint8_t* b = &bytes[static_cast<std::size_t>(height_ - 1 - y) * row];
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
}

Image FrameTarget::read_pixels() const {
  Image img{width_, height_, {}};
  read_rows(GL_RGBA, img.rgba);
  return img;
}

BgraImage FrameTarget::read_bgra() const {
  BgraImage img{width_, height_, {}};
  read_rows(GL_BGRA, img.bgra);
  return img;
}

}  // namespace es::ui
