#include "engine/core/thread_priority.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace es {
namespace {

// The learner's threads go to the background; the thread that asked is the only one moved.
TEST(ThreadPriority, RaisesTheCallingThreadsNiceOnly) {
  const int before = calling_thread_nice();
  int inside = -100, inherited = -100;
  bool moved = false;
  std::thread t([&] {
    moved = run_calling_thread_in_background();
    inside = calling_thread_nice();
    // A thread started by a background thread starts in the background (Linux copies the nice
    // value at clone), and asking again leaves it there.
    std::thread child([&] {
      inherited = calling_thread_nice();
      EXPECT_TRUE(run_calling_thread_in_background());
      EXPECT_EQ(calling_thread_nice(), inherited);
    });
    child.join();
  });
  t.join();
  ASSERT_TRUE(moved);
  EXPECT_GE(inside, kBackgroundNice);
  EXPECT_EQ(inherited, inside);
  EXPECT_EQ(calling_thread_nice(), before);
}

}  // namespace
}  // namespace es
