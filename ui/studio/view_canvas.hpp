#pragma once
// One panel's picture: a renderer FrameTarget that a DrawList is drawn into only when what it
// shows changed (a new snapshot, a resize, an edit), then shown with ImGui::Image. Redrawing on
// change rather than every frame keeps frame times low under llvmpipe.
#include <cstdint>
#include <memory>

#include "ui/draw/debug_draw.hpp"
#include "ui/gl/frame_target.hpp"
#include "ui/gl/image.hpp"

namespace es::studio {

// Order-dependent hash of the values a picture depends on.
class Key {
 public:
  template <class T>
  Key& add(const T& v) {
    const auto bytes = reinterpret_cast<const unsigned char*>(&v);
    for (std::size_t i = 0; i < sizeof(T); ++i) h_ = (h_ ^ bytes[i]) * 1099511628211ull;  // FNV-1a
    return *this;
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 1469598103934665603ull;
};

class ViewCanvas {
 public:
  explicit ViewCanvas(int samples = 1) : samples_(samples) {}
  // Whether to redraw now: at once for a new size or `view` (what the user changed: camera,
  // selection, replay step, edits), at most every `interval` seconds for new `data` (snapshots;
  // learners may publish hundreds per second, far more than anyone can read).
  bool due(std::uint64_t view, std::uint64_t data, int w, int h, double now, double interval,
           bool allow_data = true) const;
  void render(ui::DebugDraw& dd, const ui::DrawList& dl, int w, int h, std::uint64_t view, std::uint64_t data,
              double now);
  // Seconds the last redraw took (building its draw list included), measured by the caller:
  // data redraws keep to at most a third of the frames even when a picture is costly.
  void set_cost(double seconds) { cost_ = seconds; }
  // True if the last render() was for new data only (not a new size or view).
  bool last_redraw_was_data() const { return last_was_data_; }
  double cost() const { return cost_; }
  // ImGui::Image of the texture (GL's bottom-up rows flipped) at its pixel size.
  void image() const;
  bool ready() const { return target_ != nullptr; }
  ui::Image read_pixels() const { return target_->read_pixels(); }
  int width() const { return target_ ? target_->width() : 0; }
  int height() const { return target_ ? target_->height() : 0; }

 private:
  int samples_;
  std::unique_ptr<ui::FrameTarget> target_;
  std::uint64_t view_ = 0, data_ = 0;
  double drawn_at_ = -1e9;
  double cost_ = 0.0;
  bool last_was_data_ = false;
};

}  // namespace es::studio
