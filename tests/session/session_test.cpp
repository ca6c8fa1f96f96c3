// The learning session: commands reach the learner between iterations, snapshots are immutable
// and consistent, and nothing races (this test also runs under ThreadSanitizer).
#include "engine/learning/session.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <thread>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/tasks/reacher/reacher_trace.hpp"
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
  ASSERT_NE(snap->last, nullptr);
  EXPECT_EQ(snap->history.size(), static_cast<std::size_t>(snap->iteration));
  EXPECT_EQ(snap->last->rollouts.size(), 12u);
  // The first iteration is traced, so the scenes have something to replay from the start.
  ASSERT_NE(snap->traced, nullptr);
  EXPECT_NE(trace_as<ReacherTrace>(snap->traced->rollouts[0]), nullptr);
  EXPECT_LE(snap->traced->metrics.iteration, snap->last->metrics.iteration);
}

// Learning at full speed, most iterations go untraced; paused, the snapshot's last iteration has
// every trace and is the one the scenes replay, with the numbers it was learned with.
TEST(Session, PausedTheLastIterationIsTracedAndReplayed) {
  LearningSession s(tiny());
  ASSERT_TRUE(s.wait_for_iteration(20, std::chrono::seconds(60)));
  s.set_paused(true);
  std::shared_ptr<const Snapshot> snap;
  for (int i = 0; i < 6000; ++i) {
    snap = s.snapshot();
    if (snap->paused) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(snap->paused);
  ASSERT_NE(snap->last, nullptr);
  EXPECT_EQ(snap->traced, snap->last);
  EXPECT_TRUE(snap->last->traced);
  ASSERT_EQ(snap->last->rollouts.size(), 12u);
  for (std::size_t i = 0; i < snap->last->rollouts.size(); ++i) {
    EXPECT_NE(trace_as<ReacherTrace>(snap->last->rollouts[i]), nullptr);
    EXPECT_EQ(snap->last->rollouts[i].reward, snap->last->rewards[static_cast<Eigen::Index>(i)]);
  }
  EXPECT_EQ(snap->history.back().iteration, snap->last->metrics.iteration);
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
    // The UI thread: reads snapshots as fast as it can and drags the beta slider back and forth
    // over its range (1 .. 1e5).
    double beta = 1;
    while (!stop) {
      const auto snap = s.snapshot();
      if (snap->last) {
        EXPECT_EQ(snap->last->rewards.size(), 12);
        EXPECT_TRUE(snap->last->rewards.allFinite());
        EXPECT_EQ(snap->history.size(), static_cast<std::size_t>(snap->iteration));
      }
      beta = beta > 1e5 ? 1 : beta * 1.1;
      s.set_beta(beta);
    }
  });
  ASSERT_TRUE(s.wait_for_iteration(4, std::chrono::seconds(120)));
  stop = true;
  ui.join();
  EXPECT_TRUE(std::isfinite(s.snapshot()->config.update.beta));
  EXPECT_LE(s.snapshot()->config.update.beta, 1.1e5);

  // Reset to another seed: the learner starts again from the initial policy, with that seed's
  // numbers and a fresh history.
  s.set_paused(true);
  s.set_beta(500);
  s.reset(9);
  s.step();
  // The commands apply at the learner's next safe point, which may come after more iterations of
  // the old run: wait for the snapshot of the reset run itself, not for any iteration >= 1.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!(s.snapshot()->config.seed == 9u && s.snapshot()->iteration >= 1)) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "the reset run never published its first iteration";
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // paused: nothing more runs
  const auto snap = s.snapshot();
  ASSERT_EQ(snap->iteration, 1);
  ASSERT_NE(snap->last, nullptr);
  EXPECT_EQ(snap->config.seed, 9u);
  EXPECT_EQ(snap->history.size(), 1u);
  ExperimentConfig c = tiny();
  c.seed = 9;
  c.update.beta = 500;
  Learner reference(make_task(c.task, c.task_options), c.algorithm, c.outcome_space(), c.samples, c.seed, 0);
  const IterationResult first = reference.step(c.update, nullptr, false);
  EXPECT_EQ(snap->last->rewards, first.rewards);
  EXPECT_EQ(snap->policy.mean(), reference.policy().mean());
  EXPECT_EQ(snap->policy.cov(), reference.policy().cov());
}

}  // namespace
}  // namespace es

namespace es {
namespace {

TEST(SessionFile, SaveThenLoadReproducesTheSessionExactly) {
  const auto path = (std::filesystem::temp_directory_path() / "es_session_test.json").string();
  ExperimentConfig c = tiny();
  for (const std::string algo : {"empowered", "more"}) {
    c.algorithm = algo;
    LearningSession a(c, true);
    for (int i = 0; i < 3; ++i) a.step();
    ASSERT_TRUE(a.wait_for_iteration(3, std::chrono::seconds(60)));
    const auto snap = a.snapshot();
    RankingEvent e;
    e.outcome_space = snap->outcome;
    e.outcomes = snap->last->outcomes.topRows(4);
    e.order = {2, 0, 3, 1};
    a.add_ranking(e);
    a.set_alpha(500);
    ASSERT_EQ(a.save(path).get(), "");
    auto b = LearningSession::load(path);
    EXPECT_EQ(b->snapshot()->iteration, 3);
    EXPECT_EQ(b->snapshot()->history.size(), 3u);
    EXPECT_EQ(b->snapshot()->feedback->events().size(), 1u);
    for (int i = 0; i < 2; ++i) {
      a.step();
      b->step();
    }
    ASSERT_TRUE(a.wait_for_iteration(5, std::chrono::seconds(60)));
    ASSERT_TRUE(b->wait_for_iteration(5, std::chrono::seconds(60)));
    EXPECT_EQ(a.snapshot()->last->rewards, b->snapshot()->last->rewards) << algo;
    EXPECT_EQ(a.snapshot()->last->shaped, b->snapshot()->last->shaped) << algo;
    EXPECT_EQ(a.snapshot()->policy.mean(), b->snapshot()->policy.mean()) << algo;
    EXPECT_EQ(a.snapshot()->policy.cov(), b->snapshot()->policy.cov()) << algo;
  }
}

TEST(SessionFile, BrokenAndForeignFilesAreRejectedClearly) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto broken = (dir / "es_broken_session.json").string();
  const auto foreign = (dir / "es_foreign_session.json").string();
  write_file_atomically(broken, "{\"format\": \"empowered-skills-session\", ");
  write_file_atomically(foreign, "{\"task\": \"reacher\"}");
  auto message = [](const std::string& p) {
    try {
      LearningSession::load(p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message(broken).find("not valid JSON"), std::string::npos);
  EXPECT_NE(message(foreign).find("not an Empowered Skills session"), std::string::npos);
  EXPECT_NE(message((dir / "no_such_session.json").string()).find("cannot read"), std::string::npos);
}

}  // namespace
}  // namespace es
