#include "ui/studio/picture_thread.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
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
  const std::uint8_t* c = p->image.pixel(32, 20);
  EXPECT_EQ(c[0], 255);
  EXPECT_EQ(c[1], 0);
  EXPECT_EQ(c[2], 0);
  EXPECT_FALSE(pictures.take(&scene));  // taken once
  const auto q = wait_for(pictures, &outcomes, 16);
  ASSERT_TRUE(q);
  EXPECT_EQ(q->image.pixel(8, 8)[2], 255);
  EXPECT_TRUE(pictures.failed().empty());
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
  EXPECT_EQ(p->image.pixel(6, 4)[2], 255);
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
