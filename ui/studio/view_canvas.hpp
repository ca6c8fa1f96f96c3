#pragma once
// One panel's picture: a renderer FrameTarget that a DrawList is drawn into only when what it
// shows changed (a new snapshot, a resize, an edit), then shown with ImGui::Image. Redrawing on
// change rather than every frame keeps frame times low under llvmpipe.
#include <imgui.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "ui/draw/debug_draw.hpp"
#include "ui/gl/frame_target.hpp"
#include "ui/gl/image.hpp"
#include "ui/studio/frame_damage.hpp"
#include "ui/studio/picture_thread.hpp"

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
  explicit ViewCanvas(int samples = 1);
  ~ViewCanvas();
  ViewCanvas(const ViewCanvas&) = delete;
  ViewCanvas& operator=(const ViewCanvas&) = delete;
  // With a picture thread (the window), render() hands the draw list over and returns at once;
  // the canvas shows its last finished picture until the new one arrives (image() takes it).
  // Without one (headless tests), render() draws here, in the caller's context.
  void use_picture_thread(PictureThread* pictures) { pictures_ = pictures; }
  // Whether to redraw now: at once for a new size or `view` (what the user changed: camera,
  // selection, replay step, edits), at most every `interval` seconds for new `data` (snapshots;
  // learners may publish hundreds per second, far more than anyone can read).
  bool due(std::uint64_t view, std::uint64_t data, int w, int h, double now, double interval,
           bool allow_data = true) const;
  void render(ui::DebugDraw& dd, const ui::DrawList& dl, int w, int h, std::uint64_t view, std::uint64_t data,
              double now);
  // As render(), with the draw list built by `build` on the picture thread (here without one):
  // `build` must own (or share immutably) everything it reads.
  void render_later(ui::DebugDraw& dd, std::function<ui::DrawList()> build, int w, int h, std::uint64_t view,
                    std::uint64_t data, double now);
  // Seconds the last redraw took (building its draw list included), measured by the caller:
  // data redraws keep to at most a third of the frames even when a picture is costly.
  void set_cost(double seconds) { cost_ = seconds; }
  // True if the last render() was for new data only (not a new size or view).
  bool last_redraw_was_data() const { return last_was_data_; }
  double cost() const { return std::max(cost_, thread_cost_); }
  // ImGui::Image of the latest finished picture shown (a new one waits for its turn, at most one
  // a frame in the window: picture_turns.hpp) at its pixel size, or stretched to
  // `width` x `height` (a picture drawn before a resize, shown until the new one is done).
  void image(int width = 0, int height = 0);
  // How many times, in this process, a canvas redrew its texture in place (no picture thread):
  // a frame kept between frames (retained_frame.hpp) cannot see that in ImGui's draw lists.
  static std::uint64_t in_place_redraws() { return in_place_redraws_.load(std::memory_order_relaxed); }
  // Whether `texture` is a picture of a canvas alive in this process with every texel of alpha 1
  // (draw_passes.hpp skips what such a picture hides). A picture drawn here is, by construction:
  // its target is cleared to opaque white and DebugDraw blends alpha as one minus source alpha
  // over one. One from the picture thread says so itself (PictureThread::Picture::opaque).
  // The UI thread's GL names: call it there only.
  static bool shows_opaque(ImTextureID texture);
  // A framebuffer holding `texture` as its colour, for glBlitFramebuffer, if the texture is an
  // opaque picture from the picture thread (its row 0 the picture's top). The UI thread's GL
  // names: call it there only.
  struct CopySource {
    unsigned framebuffer = 0;
    int width = 0, height = 0;
  };
  static std::optional<CopySource> copy_source(ImTextureID texture);
  // The pixels of the display (ImGui's coordinates) whose picture changed since the last call
  // under a texture of the same name, which ImGui's draw lists cannot show (frame_damage.hpp):
  // a picture from the picture thread is uploaded into its canvas's texture in place, only
  // where it differs from the last (picture_changes.hpp). At most kMaxPictureChanges
  // rectangles; RetainedFrame redraws them. The UI thread's: call it there only.
  static std::vector<PixelRect> take_changed_pixels();
  // How many pictures from the picture thread were uploaded in part, in this process (tests).
  static std::uint64_t partial_uploads() { return partial_uploads_.load(std::memory_order_relaxed); }
  // Whether every canvas's texture holds the picture it last took, texel for texel (tests: a
  // picture uploaded in part must leave the texture as a whole upload would). UI thread only.
  static bool textures_hold_their_pictures();
  // Whether a finished picture can be shown.
  bool ready() const { return target_ != nullptr || shown_.width > 0; }
  ui::Image read_pixels() const;
  // The size of the picture shown.
  int width() const;
  int height() const;

 private:
  bool threaded() const;
  void note_redraw(int& w, int& h, std::uint64_t view, std::uint64_t data, double now);
  void take_finished();

  static inline std::atomic<std::uint64_t> in_place_redraws_{0};
  static inline std::atomic<std::uint64_t> partial_uploads_{0};
  void upload(const PictureThread::Picture& p);
  void place_changes(float w, float h);  // after the image is drawn, where it is on the screen
  int samples_;
  int taken_frame_ = -1;                           // ImGui's frame count at the last picture taken
  std::optional<PictureThread::Picture> pending_;  // finished, waiting for its turn (picture_turns.hpp)
  std::unique_ptr<ui::FrameTarget> target_;        // drawn here (no picture thread)
  PictureThread* pictures_ = nullptr;
  struct Uploaded {
    unsigned texture = 0;
    unsigned framebuffer = 0;  // the texture as its colour (copy_source)
    int width = 0, height = 0;
    bool opaque = false;
  };
  Uploaded uploaded_;                                    // from the picture thread: its latest picture
  static const Uploaded* uploaded(ImTextureID texture);  // of the canvases alive, or null
  // What the last upload changed, in the picture's pixels, for image() to place on the screen;
  // none once placed.
  PictureChanges uploaded_changes_{false, {}};
  ui::BgraImage shown_;  // the last one, kept for read_pixels()
  int asked_w_ = 0, asked_h_ = 0;
  std::uint64_t view_ = 0, data_ = 0;
  double drawn_at_ = -1e9;
  double cost_ = 0.0, thread_cost_ = 0.0;
  bool last_was_data_ = false;
};

}  // namespace es::studio
