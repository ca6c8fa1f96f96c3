#include "engine/core/thread_priority.hpp"

#include <gtest/gtest.h>
#include <sched.h>

#include <thread>

namespace es {
namespace {

// The learner's threads go to the background, as batch threads (which do not preempt the UI
// thread when woken); the thread that asked is the only one moved.
TEST(ThreadPriority, RaisesTheCallingThreadsNiceOnlyAndMakesItABatchThread) {
  const int before = calling_thread_nice();
  const int policy_before = calling_thread_policy();
  int inside = -100, inherited = -100, policy_inside = -1, policy_inherited = -1;
  bool moved = false;
  std::thread t([&] {
    moved = run_calling_thread_in_background();
    inside = calling_thread_nice();
    policy_inside = calling_thread_policy();
    // A thread started by a background thread starts in the background (Linux copies the nice
    // value at clone), and asking again leaves it there.
    std::thread child([&] {
      inherited = calling_thread_nice();
      policy_inherited = calling_thread_policy();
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
  EXPECT_EQ(policy_inside, SCHED_BATCH);
  EXPECT_EQ(policy_inherited, SCHED_BATCH);
  EXPECT_EQ(calling_thread_policy(), policy_before);
}

}  // namespace
}  // namespace es
