#include "ui/studio/picture_thread.hpp"

#include <chrono>
#include <exception>

#include "engine/core/thread_priority.hpp"
#include "ui/draw/debug_draw.hpp"
#include "ui/gl/frame_target.hpp"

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
    waiting_[canvas] = Job{std::move(build), width, height};
  }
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
  // Below the UI thread and the learner (nice 10): a frame is never held up by a picture. The
  // rasterising itself is not lowered: Mesa 22.3's llvmpipe starts one pair of rasteriser
  // threads, shared by this context and the window's, at the nice of the UI thread that made the
  // first context (two llvmpipe threads in a running window, both at nice 0). A late picture is
  // shown from its last version meanwhile. Measured with gui_bench.sh (300 frames, same runs): at nice
  // 5, app.frame() p95 3.0 / 1.1 / 3.1 ms (reacher / table tennis / puck); at 15, 1.1 / 0.3 /
  // 1.3 ms, the learner's rate unchanged.
  run_calling_thread_in_background(kPictureNice);
  try {
    const std::unique_ptr<PictureContext> context = make_context();
    {
      // GL objects of this context, gone before it is.
      ui::DebugDraw dd;
      std::map<const void*, std::unique_ptr<ui::FrameTarget>> targets;
      for (;;) {
        const void* canvas = nullptr;
        Job job;
        {
          std::unique_lock lock(mutex_);
          wake_.wait(lock, [&] { return stop_ || !waiting_.empty(); });
          if (stop_) break;
          canvas = waiting_.begin()->first;
          job = std::move(waiting_.begin()->second);
          waiting_.erase(waiting_.begin());
        }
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
        Picture p{target->read_pixels(), 0.0};
        p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::lock_guard lock(mutex_);
        finished_[canvas] = std::move(p);
      }
    }
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    failed_ = e.what();
  }
}

}  // namespace es::studio
