#include "ui/studio/picture_thread.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "ui/headless/headless_context.hpp"

namespace es::studio {
namespace {

struct HeadlessPictureContext : PictureContext {
  std::unique_ptr<ui::HeadlessContext> context = ui::make_headless_context();
};

PictureThread::ContextFactory headless() {
  return [] { return std::make_unique<HeadlessPictureContext>(); };
}

// A w x h picture filled with `c`.
std::function<ui::DrawList()> filled(int w, int h, ui::Color c) {
  return [w, h, c] {
    ui::DrawList dl;
    dl.begin_overlay(static_cast<float>(w), static_cast<float>(h));
    dl.quad({0, 0}, {static_cast<float>(w), 0}, {static_cast<float>(w), static_cast<float>(h)},
            {0, static_cast<float>(h)}, c);
    return dl;
  };
}

// Polls as the UI thread does, once a "frame", until a picture of `width` arrives.
std::optional<PictureThread::Picture> wait_for(PictureThread& t, const void* canvas, int width) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline) {
    if (auto p = t.take(canvas); p && p->image.width == width) return p;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return std::nullopt;
}

// Submitting never waits; a newer job replaces one not started; the picture that finally comes
// is the last one asked for, drawn (its pixels), per canvas.
TEST(PictureThread, DrawsTheLatestJobOfEachCanvasOffTheCallingThread) {
  PictureThread pictures(headless());
  int scene = 0, outcomes = 0;
  const auto t0 = std::chrono::steady_clock::now();
  pictures.submit(&scene, filled(32, 20, ui::Color::rgb(0x00ff00)), 32, 20);
  pictures.submit(&scene, filled(48, 30, ui::Color::rgb(0x0000ff)), 48, 30);
  pictures.submit(&scene, filled(64, 40, ui::Color::rgb(0xff0000)), 64, 40);
  pictures.submit(&outcomes, filled(16, 16, ui::Color::rgb(0x0000ff)), 16, 16);
  pictures.wake();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.5);
  const auto p = wait_for(pictures, &scene, 64);
  ASSERT_TRUE(p) << pictures.failed();
  EXPECT_EQ(p->image.height, 40);
  EXPECT_GT(p->seconds, 0.0);
  const ui::Image rgba = ui::to_rgba(p->image);
  const std::uint8_t* c = rgba.pixel(32, 20);
  EXPECT_EQ(c[0], 255);
  EXPECT_EQ(c[1], 0);
  EXPECT_EQ(c[2], 0);
  EXPECT_FALSE(pictures.take(&scene));  // taken once
  const auto q = wait_for(pictures, &outcomes, 16);
  ASSERT_TRUE(q);
  EXPECT_EQ(ui::to_rgba(q->image).pixel(8, 8)[2], 255);
  EXPECT_TRUE(pictures.failed().empty());
}

// A canvas that asks again while its picture is drawn (the scene's replay does, every frame)
// waits behind the canvases that asked before it: the outcomes, asked for during the scene's
// picture, are drawn before the scene's next one, whatever the order of their addresses.
TEST(PictureThread, CanvasesAreDrawnInTheOrderTheyBeganToWait) {
  PictureThread pictures(headless());
  int canvases[2] = {0, 0};
  const void* scene = &canvases[0];  // the lower address (a map's first)
  const void* outcomes = &canvases[1];
  std::mutex m;
  std::condition_variable cv;
  bool drawing = false, go_on = false;
  std::vector<int> order;  // widths of the pictures as their drawing began
  const auto note = [&](int w) {
    std::lock_guard lock(m);
    order.push_back(w);
  };
  pictures.submit(
      scene,
      [&, draw = filled(10, 8, ui::Color::rgb(0x00ff00))] {
        {
          std::unique_lock lock(m);
          order.push_back(10);
          drawing = true;
          cv.notify_all();
          cv.wait(lock, [&] { return go_on; });
        }
        return draw();
      },
      10, 8);
  pictures.wake();
  {
    std::unique_lock lock(m);
    ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(20), [&] { return drawing; })) << pictures.failed();
  }
  pictures.submit(
      outcomes, [&, draw = filled(16, 16, ui::Color::rgb(0x0000ff))] { return note(16), draw(); }, 16, 16);
  pictures.submit(
      scene, [&, draw = filled(12, 8, ui::Color::rgb(0xff0000))] { return note(12), draw(); }, 12, 8);
  {
    std::lock_guard lock(m);
    go_on = true;
  }
  cv.notify_all();
  pictures.wake();
  ASSERT_TRUE(wait_for(pictures, scene, 12)) << pictures.failed();
  ASSERT_TRUE(wait_for(pictures, outcomes, 16)) << pictures.failed();
  std::lock_guard lock(m);
  EXPECT_EQ(order, (std::vector<int>{10, 16, 12}));
}

// The thread sleeps through a submit and draws once woken: the window wakes it after each swap,
// never in mid-frame (PictureThread::wake).
TEST(PictureThread, ASubmitAloneDoesNotWakeItAWakeDoes) {
  PictureThread pictures(headless());
  int scene = 0;
  pictures.submit(&scene, filled(8, 8, ui::Color::rgb(0x00ff00)), 8, 8);
  pictures.wake();
  ASSERT_TRUE(wait_for(pictures, &scene, 8)) << pictures.failed();
  // Long enough for the thread to be back in its wait even on a loaded machine (it runs at nice 15).
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const int drawn = pictures.drawn();
  pictures.submit(&scene, filled(12, 8, ui::Color::rgb(0x0000ff)), 12, 8);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(pictures.drawn(), drawn);
  EXPECT_FALSE(pictures.take(&scene));
  pictures.wake();
  const auto p = wait_for(pictures, &scene, 12);
  ASSERT_TRUE(p);
  EXPECT_EQ(ui::to_rgba(p->image).pixel(6, 4)[2], 255);
}

// What the UI thread releases (snapshots it no longer shows) is freed on the picture thread.
TEST(PictureThread, FreesWhatItIsHandedOnItsOwnThread) {
  struct Recorder {
    Recorder(std::atomic<bool>* d, std::thread::id* f) : done(d), freed_on(f) {}
    std::atomic<bool>* done;
    std::thread::id* freed_on;
    ~Recorder() {
      *freed_on = std::this_thread::get_id();
      done->store(true);
    }
  };
  std::atomic<bool> done{false};
  std::thread::id freed_on;
  PictureThread pictures(headless());
  {
    std::vector<std::shared_ptr<const void>> objects;
    objects.push_back(std::make_shared<const Recorder>(&done, &freed_on));
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    pictures.release(std::move(objects));
    pictures.wake();
    while (!done && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  ASSERT_TRUE(done);
  EXPECT_NE(freed_on, std::this_thread::get_id());
}

// A thread that cannot make its context says why (the canvases then draw on the UI thread).
TEST(PictureThread, ReportsAContextItCouldNotMake) {
  PictureThread pictures([]() -> std::unique_ptr<PictureContext> { throw std::runtime_error("no display"); });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (pictures.failed().empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(pictures.failed(), "no display");
}

}  // namespace
}  // namespace es::studio
