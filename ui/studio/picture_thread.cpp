#include "ui/studio/picture_thread.hpp"

#include <algorithm>
#include <chrono>
#include <exception>

#include "engine/core/thread_priority.hpp"
#include "ui/draw/debug_draw.hpp"
#include "ui/gl/frame_target.hpp"
#include "ui/studio/picture_changes.hpp"

namespace es::studio {

namespace {
constexpr int kPictureNice = 15;
}  // namespace

PictureThread::PictureThread(ContextFactory make_context)
    : thread_([this, make_context = std::move(make_context)] { run(make_context); }) {}

PictureThread::~PictureThread() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void PictureThread::submit(const void* canvas, std::function<ui::DrawList()> build, int width, int height) {
  {
    std::lock_guard lock(mutex_);
    Job& job = waiting_[canvas];
    const std::uint64_t queued = job.build ? job.queued : ++submitted_;
    // A job replaced before it started may hold the last reference to a snapshot.
    if (job.build && !has_failed()) released_.push_back(std::make_shared<const Job>(std::move(job)));
    job = Job{std::move(build), width, height, queued};
  }
}

void PictureThread::release(std::vector<std::shared_ptr<const void>> objects) {
  if (objects.empty() || has_failed()) return;  // (a stopped thread frees nothing: drop them here)
  {
    std::lock_guard lock(mutex_);
    released_.insert(released_.end(), std::make_move_iterator(objects.begin()), std::make_move_iterator(objects.end()));
  }
}

void PictureThread::wake() {
  wake_.notify_one();
}

std::optional<PictureThread::Picture> PictureThread::take(const void* canvas) {
  std::lock_guard lock(mutex_);
  const auto it = finished_.find(canvas);
  if (it == finished_.end()) return std::nullopt;
  Picture p = std::move(it->second);
  finished_.erase(it);
  return p;
}

std::string PictureThread::failed() const {
  std::lock_guard lock(mutex_);
  return failed_;
}

void PictureThread::run(const ContextFactory& make_context) {
  // Below the UI thread and the learner (nice 10), as a batch thread that does not preempt the
  // UI thread when woken (engine/core/thread_priority.hpp): a frame is never held up by a
  // picture. The rasteriser threads of this thread's context (an llvmpipe screen of its own
  // where EGL gives one, glfw_window.cpp) are started from here and inherit both; a hidden
  // window's context shares the window's, at the UI thread's priority. A late picture is shown
  // from its last version meanwhile. Measured with gui_bench.sh (300 frames, same runs): at nice
  // 5, app.frame() p95 3.0 / 1.1 / 3.1 ms (reacher / table tennis / puck); at 15, 1.1 / 0.3 /
  // 1.3 ms, the learner's rate unchanged.
  run_calling_thread_in_background(kPictureNice);
  try {
    const std::unique_ptr<PictureContext> context = make_context();
    {
      // GL objects of this context, gone before it is.
      ui::DebugDraw dd;
      std::map<const void*, std::unique_ptr<ui::FrameTarget>> targets;
      std::map<const void*, ui::BgraImage> last_drawn;  // each canvas's last picture, to compare with
      for (;;) {
        const void* canvas = nullptr;
        Job job;
        std::vector<std::shared_ptr<const void>> released;  // dropped here, outside the lock
        {
          std::unique_lock lock(mutex_);
          wake_.wait(lock, [&] { return stop_ || !waiting_.empty() || !released_.empty(); });
          if (stop_) break;
          released.swap(released_);
          if (waiting_.empty()) continue;
          const auto first = std::min_element(waiting_.begin(), waiting_.end(), [](const auto& a, const auto& b) {
            return a.second.queued < b.second.queued;
          });
          canvas = first->first;
          job = std::move(first->second);
          waiting_.erase(first);
        }
        released.clear();
        const auto t0 = std::chrono::steady_clock::now();
        const ui::DrawList dl = job.build();
        auto& target = targets[canvas];
        if (!target) {
          target = std::make_unique<ui::FrameTarget>(job.width, job.height, 1);
        } else {
          target->resize(job.width, job.height);
        }
        target->begin(1, 1, 1, 1);
        dd.draw(dl, job.width, job.height);
        target->resolve();
        Picture p;
        p.image = target->read_bgra();
        p.opaque = true;
        for (std::size_t a = 3; a < p.image.bgra.size() && p.opaque; a += 4) p.opaque = p.image.bgra[a] == 0xFF;
        ui::BgraImage& last = last_drawn[canvas];
        p.changed = changed_pixels(last, p.image);
        last = p.image;
        p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        // The lock is held for a swap only (and, over a picture the UI thread did not take, the
        // union of a few rectangles: the new one shows what changed since the UI thread's). The
        // picture it replaces is freed after it: freeing an image is an munmap, and this thread
        // runs below the UI thread, so any wait while it holds the lock would be the UI thread's.
        {
          std::lock_guard lock(mutex_);
          const auto untaken = finished_.find(canvas);
          if (untaken != finished_.end()) p.changed = changes_over_both(untaken->second.changed, p.changed);
          std::swap(finished_[canvas], p);
        }
        drawn_.fetch_add(1, std::memory_order_relaxed);
      }
    }
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    failed_ = e.what();
    has_failed_.store(true, std::memory_order_release);
  }
}

}  // namespace es::studio
