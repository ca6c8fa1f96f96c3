#pragma once
// Draws the window's pictures on a thread of their own, in a GL context of their own, so that the
// UI thread never waits for one. Under llvmpipe a picture's draw calls cost milliseconds on the
// thread that makes them (vertex processing and triangle setup happen there) and then more while
// the rasteriser threads finish; on the UI thread that was most of a frame whenever a picture
// was redrawn.
//
// The UI thread hands over a DrawList's builder with submit() and goes on; the picture thread
// builds the list (copying a snapshot's traces into a scene is itself milliseconds) and draws it
// into a FrameTarget, reads it back and leaves the Image for take(), which the UI thread calls
// each frame and uploads into the canvas's texture. The two threads share only what this class
// guards with its one mutex: the jobs waiting (one per canvas, a newer one replaces an older one
// nobody has started), the pictures finished (one per canvas, the latest) and what the UI thread
// hands over to be released (snapshots it no longer shows, jobs replaced before they started).
// No GL object is shared: each context has its own, so nothing depends on a driver's context
// sharing.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "ui/draw/draw_list.hpp"
#include "ui/gl/image.hpp"
#include "ui/studio/picture_changes.hpp"

namespace es::studio {

// A GL 3.3 context current on the thread that made it, for as long as it lives.
class PictureContext {
 public:
  virtual ~PictureContext() = default;
};

class PictureThread {
 public:
  // Called on the picture thread: makes a context current there (the window: a hidden one;
  // tests: a headless one). If it throws, the thread stops and failed() says why.
  using ContextFactory = std::function<std::unique_ptr<PictureContext>()>;
  struct Picture {
    ui::BgraImage image;   // in the window's byte order (view_canvas.cpp says why)
    double seconds = 0.0;  // the picture thread's time for it (draw, rasterise, read back)
    bool opaque = false;   // every pixel of alpha 1 (checked here, off the UI thread)
    // The pixels that differ from the canvas's picture before this one (and the one before
    // that, where the UI thread never took it). Found here, off the UI thread.
    PictureChanges changed;
  };

  explicit PictureThread(ContextFactory make_context);
  ~PictureThread();
  PictureThread(const PictureThread&) = delete;
  PictureThread& operator=(const PictureThread&) = delete;

  // submit and release queue work and never wait for drawing; neither wakes the thread (wake()).
  // The job replaces `canvas`'s job if that has not started, in its place: the canvases waiting
  // are drawn in the order they began to wait, so a canvas asking for a picture every frame (the
  // scene's replay) cannot keep the others waiting. (Taken in the order of their addresses, the
  // scene's, the first, went first every time: the learning curves of an idle window stopped at
  // iteration 11 of 108 on table tennis, 270 of 5436 on the reacher.) `build` runs on the picture thread
  // and must own (or share immutably) everything it reads.
  void submit(const void* canvas, std::function<ui::DrawList()> build, int width, int height);
  // Lets the picture thread drop these references: the last owner of a snapshot frees its
  // traces (thousands of vectors for a table tennis iteration, 1.6 ms measured), and that should
  // not be the UI thread.
  void release(std::vector<std::shared_ptr<const void>> objects);
  // Wakes the thread for what submit and release queued. The window calls it once a frame,
  // after the buffer swap, when the UI thread is about to wait for the next frame anyway. Woken
  // in mid-frame (by submit, as before), the picture thread took the UI thread's core for 3-5 ms
  // in one frame of twenty, inside the submit call (table tennis, idle pace, kernel 6.18);
  // woken after the swap, the idle window's app.frame() p95 fell from 3.8 to 0.4 ms.
  void wake();
  // The latest picture of `canvas` finished since the last call, if any.
  std::optional<Picture> take(const void* canvas);
  // Empty while the thread works; the reason once it has stopped on an error.
  std::string failed() const;
  // Pictures drawn so far (for the window's frame-time report).
  int drawn() const { return drawn_.load(std::memory_order_relaxed); }
  // Whether the thread has stopped on an error (no lock).
  bool has_failed() const { return has_failed_.load(std::memory_order_acquire); }

 private:
  struct Job {
    std::function<ui::DrawList()> build;
    int width = 0, height = 0;
    std::uint64_t queued = 0;  // when its canvas began waiting (a replaced job keeps its place)
  };
  void run(const ContextFactory& make_context);

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::map<const void*, Job> waiting_;  // drawn in the order their canvases began to wait
  std::uint64_t submitted_ = 0;
  std::map<const void*, Picture> finished_;
  std::vector<std::shared_ptr<const void>> released_;  // dropped by the picture thread
  std::string failed_;
  std::atomic<bool> has_failed_{false};
  std::atomic<int> drawn_{0};
  bool stop_ = false;
  std::thread thread_;  // last: started once the members above exist
};

}  // namespace es::studio
