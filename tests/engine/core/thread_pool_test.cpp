// The thread pool under failure: a worker that cannot be started is reported, the ones already
// running are joined (not left waiting on a condition variable the unwinding constructor
// destroys, which froze `--threads 1000` under `ulimit -u`), and thread counts are capped.
#include "engine/core/thread_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <system_error>

#include "engine/core/error.hpp"
#include "engine/core/limits.hpp"

namespace es {
namespace {

// Runs f on its own thread and fails the whole test binary if it does not return within the
// timeout: a hang must be a failure, not a test that never ends.
template <class F>
void within_seconds(int seconds, F f) {
  auto done = std::async(std::launch::async, std::move(f));
  if (done.wait_for(std::chrono::seconds(seconds)) == std::future_status::timeout) {
    std::fprintf(stderr, "FAILED: did not return within %d s (a hang)\n", seconds);
    std::_Exit(1);
  }
  done.get();
}

TEST(ThreadPool, AThreadThatCannotStartIsReportedAndTheStartedOnesAreJoined) {
  std::atomic<int> started{0}, exited{0};
  // The system refuses the fifth thread, as pthread_create does under `ulimit -u`.
  const ThreadFactory factory = [&](std::function<void()> body) {
    if (started == 4) throw std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again));
    ++started;
    return std::thread([body = std::move(body), &exited] {
      body();
      ++exited;
    });
  };
  within_seconds(20, [&] {
    try {
      ThreadPool pool(16, factory);
      ADD_FAILURE() << "a pool was built without its threads";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("cannot start worker thread 6 of 16"), std::string::npos) << what;
      EXPECT_NE(what.find("Resource temporarily unavailable"), std::string::npos) << what;
    }
  });
  EXPECT_EQ(started, 4);
  EXPECT_EQ(exited, 4);  // every started worker left its loop and was joined
}

TEST(ThreadPool, ThreadCountsBeyondTheCapAreRejectedBeforeAnyThreadStarts) {
  int calls = 0;
  const ThreadFactory factory = [&](std::function<void()> body) {
    ++calls;
    return std::thread(std::move(body));
  };
  EXPECT_THROW(ThreadPool(static_cast<std::size_t>(limits::kMaxThreads) + 1, factory), InputError);
  EXPECT_THROW(ThreadPool(100000, factory), InputError);
  EXPECT_EQ(calls, 0);
  ThreadPool pool(static_cast<std::size_t>(limits::kMaxThreads), factory);
  EXPECT_EQ(calls, limits::kMaxThreads - 1);  // the caller is the last thread
  EXPECT_EQ(pool.size(), static_cast<std::size_t>(limits::kMaxThreads));
}

TEST(ThreadPool, RunsEveryIndexOnceAndRethrowsABodysException) {
  within_seconds(20, [] {
    ThreadPool pool(4);
    std::vector<int> hits(1000, 0);
    pool.parallel_for(hits.size(), [&](std::size_t i) { ++hits[i]; });
    for (int h : hits) EXPECT_EQ(h, 1);
    EXPECT_THROW(pool.parallel_for(10,
                                   [](std::size_t i) {
                                     if (i == 7) throw std::runtime_error("seven");
                                   }),
                 std::runtime_error);
    pool.parallel_for(3, [&](std::size_t i) { hits[i] = 5; });  // still usable afterwards
    EXPECT_EQ(hits[2], 5);
  });
}

}  // namespace
}  // namespace es
