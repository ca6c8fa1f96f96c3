#pragma once
// A progress bar on stderr for long runs; safe to tick from several threads.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace es::app {

class ProgressBar {
 public:
  ProgressBar(std::string label, long total, bool enabled)
      : label_(std::move(label)), total_(total), enabled_(enabled), start_(std::chrono::steady_clock::now()) {}
  ~ProgressBar() { finish(); }
  void tick() {
    const long done = ++done_;
    if (!enabled_) return;
    std::lock_guard lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    if (done < total_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const int width = 30;
    const int filled = static_cast<int>(width * done / std::max(total_, 1L));
    const double secs = std::chrono::duration<double>(now - start_).count();
    std::fprintf(stderr, "\r%s [%s%s] %ld/%ld %.1fs", label_.c_str(), std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), done, total_, secs);
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_ && !finished_) std::fprintf(stderr, "\n");
    finished_ = true;
  }

 private:
  std::string label_;
  long total_;
  bool enabled_;
  bool finished_ = false;
  std::atomic<long> done_{0};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, last_{};
};

}  // namespace es::app
