// The learning session: commands reach the learner between iterations, snapshots are immutable
// and consistent, and nothing races (this test also runs under ThreadSanitizer).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "engine/learning/session.hpp"
#include "engine/tasks/task_registry.hpp"

namespace es {
namespace {

ExperimentConfig tiny() {
  ExperimentConfig c;
  c.algorithm = "empowered";
  c.update.beta = 100;
  c.samples = 12;
  c.threads = 2;
  c.seed = 3;
  return c;
}

TEST(Session, RunsIterationsInTheBackgroundAndPublishesSnapshots) {
  LearningSession s(tiny());
  ASSERT_TRUE(s.wait_for_iteration(3, std::chrono::seconds(60)));
  const auto snap = s.snapshot();
  ASSERT_TRUE(snap->last.has_value());
  EXPECT_EQ(snap->history.size(), static_cast<std::size_t>(snap->iteration));
  EXPECT_EQ(snap->last->rollouts.size(), 12u);
  EXPECT_TRUE(std::holds_alternative<ReacherTrace>(snap->last->rollouts[0].trace));
}

TEST(Session, CommandsApplyBetweenIterations) {
  LearningSession s(tiny(), /*start_paused=*/true);
  s.set_beta(1234.5);
  s.set_outcome("end-effector");
  s.step();
  ASSERT_TRUE(s.wait_for_iteration(1, std::chrono::seconds(60)));
  const auto snap = s.snapshot();
  EXPECT_DOUBLE_EQ(snap->config.update.beta, 1234.5);
  EXPECT_EQ(snap->outcome, "end-effector");
  EXPECT_EQ(snap->iteration, 1);
  // Paused: no further iterations happen by themselves.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(s.snapshot()->iteration, 1);
  // A bad command is reported, not fatal.
  s.set_outcome("no-such-space");
  s.step();
  ASSERT_TRUE(s.wait_for_iteration(2, std::chrono::seconds(60)));
  EXPECT_EQ(s.snapshot()->outcome, "end-effector");
  bool reported = false;
  for (const auto& m : s.snapshot()->messages) reported |= m.find("no-such-space") != std::string::npos;
  EXPECT_TRUE(reported);
}

TEST(Session, PausedSteppingMatchesABatchRun) {
  ExperimentConfig c = tiny();
  LearningSession s(c, true);
  for (int i = 0; i < 3; ++i) s.step();
  ASSERT_TRUE(s.wait_for_iteration(3, std::chrono::seconds(60)));
  Learner reference(make_task(c.task, c.task_options), c.algorithm, "middle-joint", c.samples, c.seed, 0);
  IterationResult last;
  for (int i = 0; i < 3; ++i) last = reference.step(c.update, nullptr, false);
  EXPECT_EQ(s.snapshot()->last->rewards, last.rewards);
  EXPECT_EQ(s.snapshot()->policy.mean(), reference.policy().mean());
}

TEST(Session, ConcurrentReadersAndWritersDoNotRace) {
  LearningSession s(tiny());
  std::atomic<bool> stop{false};
  std::thread ui([&] {
    // The UI thread: reads snapshots as fast as it can and drags the beta slider.
    double beta = 1;
    while (!stop) {
      const auto snap = s.snapshot();
      if (snap->last) {
        double sum = snap->last->rewards.sum();
        (void)sum;
      }
      s.set_beta(beta *= 1.1);
    }
  });
  ASSERT_TRUE(s.wait_for_iteration(4, std::chrono::seconds(120)));
  s.set_paused(true);
  s.reset(9);
  s.set_paused(false);
  ASSERT_TRUE(s.wait_for_iteration(1, std::chrono::seconds(60)));
  stop = true;
  ui.join();
}

}  // namespace
}  // namespace es
