#pragma once
// The render target shared by the window and the exporter: a multisampled framebuffer object
// (colour, and depth unless asked for colour only) that views draw into, resolved into a plain
// texture that the window shows (e.g. with ImGui::Image) and the exporter reads back.
#include <cstdint>
#include <vector>

#include "ui/gl/image.hpp"

namespace es::ui {

// Whether a target has a depth and stencil buffer. 2-D drawing (ImGui's frames) needs none, and
// llvmpipe rasterises into a framebuffer without one faster even with the depth test off: the
// numbers an idle learning window redraws took 0.55 ms of rasteriser time against 0.79 ms with
// one (table tennis, the same frames).
enum class Depth { with_depth, colour_only };

class FrameTarget {
 public:
  // samples is clamped to GL_MAX_SAMPLES; 1 means no multisampling (drawn straight into the
  // texture, resolve() does nothing).
  FrameTarget(int width, int height, int samples = 4, Depth depth = Depth::with_depth);
  ~FrameTarget();
  FrameTarget(const FrameTarget&) = delete;
  FrameTarget& operator=(const FrameTarget&) = delete;

  void resize(int width, int height);
  // Binds the multisampled framebuffer, sets the viewport and clears to `rgba`.
  void begin(float r = 1, float g = 1, float b = 1, float a = 1);
  // Binds the framebuffer views draw into and sets the viewport, keeping what it holds.
  void bind();
  // Blits the multisampled buffer into the resolve texture.
  void resolve();
  // Reads the resolved texture back (call resolve() first), top row first.
  Image read_pixels() const;
  // The same in B, G, R, A order (image.hpp), converted by the driver as it reads.
  BgraImage read_bgra() const;

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }
  Depth depth() const { return depth_; }
  unsigned texture() const { return resolve_texture_; }
  // The framebuffer of the resolve texture (what a blit copies from).
  unsigned framebuffer() const { return resolve_fbo_; }

 private:
  void create();
  void destroy();
  void read_rows(unsigned format, std::vector<std::uint8_t>& bytes) const;

  int width_ = 0, height_ = 0, samples_ = 1;
  Depth depth_ = Depth::with_depth;
  unsigned msaa_fbo_ = 0, msaa_color_ = 0, msaa_depth_ = 0;
  unsigned resolve_fbo_ = 0, resolve_texture_ = 0;
};

}  // namespace es::ui
