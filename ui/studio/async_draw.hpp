#pragma once
// Builds a picture's draw list on a worker thread. Draw lists are plain CPU data, so a costly
// view (the outcome density heatmap evaluates the RBF density on a 140 x 140 grid) never
// stalls a frame: the canvas keeps showing the previous picture until the new one is ready,
// then only the GL upload and draw happen on the UI thread.
#include <chrono>
#include <functional>
#include <future>

#include "ui/draw/draw_list.hpp"
#include "ui/studio/view_canvas.hpp"

namespace es::studio {

// Whether a worker's result can be taken now without waiting (the UI thread's only question).
template <class T>
bool job_ready(const std::future<T>& f) {
  return f.valid() && f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

class AsyncDrawList {
 public:
  bool busy() const { return job_.valid(); }
  // `build` must own copies of everything it reads (it runs on another thread).
  void start(std::function<ui::DrawList()> build, std::uint64_t view, std::uint64_t data, int w, int h) {
    view_ = view;
    data_ = data;
    w_ = w;
    h_ = h;
    job_ = std::async(std::launch::async, [build = std::move(build)] {
      const auto t0 = std::chrono::steady_clock::now();
      ui::DrawList dl = build();
      return std::make_pair(std::move(dl),
                            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    });
  }
  // Draws a finished list into `canvas`; true if it did (never waits for an unfinished one).
  bool finish(ViewCanvas& canvas, ui::DebugDraw& dd, double now) {
    if (!job_ready(job_)) return false;
    auto [dl, cost] = job_.get();
    canvas.render(dd, dl, w_, h_, view_, data_, now);
    canvas.set_cost(cost);
    return true;
  }

 private:
  std::future<std::pair<ui::DrawList, double>> job_;
  std::uint64_t view_ = 0, data_ = 0;
  int w_ = 0, h_ = 0;
};

}  // namespace es::studio
