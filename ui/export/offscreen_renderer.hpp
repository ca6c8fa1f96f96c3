#pragma once
// Headless drawing in one object: a headless GL context, a multisampled FrameTarget and the
// DebugDraw batches. render() draws a DrawList and reads the frame back as an Image.
#include <memory>
#include <string>

#include "ui/draw/debug_draw.hpp"
#include "ui/draw/draw_list.hpp"
#include "ui/gl/frame_target.hpp"
#include "ui/gl/image.hpp"
#include "ui/headless/headless_context.hpp"

namespace es::ui {

class OffscreenRenderer {
 public:
  // `samples` applies to draw lists with 3-D (depth-tested) layers, where only the meshes'
  // silhouettes alias without multisampling (the line, point and text shaders antialias by
  // distance). One sample is the default: llvmpipe's 4x MSAA makes the table tennis scene 2.9x
  // slower (84 against 29 ms at 1280x720, most of it vertex and setup work on the calling
  // thread); `figures` asks for kPrintSamples.
  static constexpr int kPrintSamples = 4;
  explicit OffscreenRenderer(int samples = 1, const std::string& backend = default_headless_backend());
  ~OffscreenRenderer();

  // Draws without reading back (for timing); the result stays in target().
  void draw(const DrawList& dl, int width, int height, Color background = colors::kWhite);
  Image read_back();
  // Waits until the GPU (llvmpipe) has finished all drawing, for timings.
  void finish();
  Image render(const DrawList& dl, int width, int height, Color background = colors::kWhite);

  const GlInfo& info() const { return context_->info(); }
  std::string backend() const { return context_->backend(); }
  FrameTarget& target() { return *target_; }

 private:
  std::unique_ptr<HeadlessContext> context_;
  std::unique_ptr<DebugDraw> debug_draw_;
  std::unique_ptr<FrameTarget> target_;
  int samples_;
};

}  // namespace es::ui
