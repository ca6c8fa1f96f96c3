// The live library's collection (ui/studio/skills_state.hpp): one set per iteration seen, at most
// kIterations kept, and everything forgotten when the task's options or the outcome space change
// or the learner was reset, including for a task whose key the state kept from the last frame.
#include "ui/studio/skills_state.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "engine/tasks/task_registry.hpp"

using es::studio::SkillsState;

namespace {

std::shared_ptr<const es::Task> reacher(double target_x) {
  return es::make_task("reacher", nlohmann::json{{"target", {target_x, 0.5}}});
}

es::Snapshot snapshot(std::shared_ptr<const es::Task> task, const std::string& outcome, int iteration) {
  es::Snapshot s;
  s.config.task = "reacher";
  s.task = std::move(task);
  s.outcome = outcome;
  s.iteration = iteration;
  auto r = std::make_shared<es::IterationResult>();
  r->theta = es::Mat::Constant(3, 2, iteration);
  r->outcomes = es::Mat::Zero(3, 2);
  r->rewards = es::Vec::Zero(3);
  s.last = r;
  return s;
}

TEST(SkillsState, CollectsEachIterationOnceAndForgetsWhenTheTaskOrOutcomeSpaceChanges) {
  SkillsState st;
  const auto task = reacher(1.0);
  for (int frame = 0; frame < 3; ++frame) st.collect(snapshot(task, "end-effector", 1));  // one iteration, three frames
  EXPECT_EQ(st.iterations(), 1);
  st.collect(snapshot(task, "end-effector", 2));
  EXPECT_EQ(st.iterations(), 2);
  EXPECT_EQ(st.skills(), 6);
  for (int i = 3; i < 3 + 2 * SkillsState::kIterations; ++i) st.collect(snapshot(task, "end-effector", i));
  EXPECT_EQ(st.iterations(), SkillsState::kIterations);

  st.collect(snapshot(task, "middle-joint", 30));  // the same task, another outcome space
  EXPECT_EQ(st.iterations(), 1);
  st.collect(snapshot(reacher(0.5), "middle-joint", 31));  // other options: another task object
  EXPECT_EQ(st.iterations(), 1);
  st.collect(snapshot(reacher(0.5), "middle-joint", 32));  // the same options again: kept
  EXPECT_EQ(st.iterations(), 2);
  st.collect(snapshot(reacher(0.5), "middle-joint", 5));  // the learner was reset
  EXPECT_EQ(st.iterations(), 1);
}

}  // namespace
