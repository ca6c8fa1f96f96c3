#include "engine/learning/learner.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/tasks/task_registry.hpp"

namespace es {
namespace {

UpdateSettings settings() {
  UpdateSettings s;
  s.epsilon = 0.5;
  s.beta = 100;
  return s;
}

void expect_same_numbers(const IterationResult& a, const IterationResult& b) {
  ASSERT_EQ(a.rollouts.size(), b.rollouts.size());
  EXPECT_EQ(a.rewards, b.rewards);
  EXPECT_EQ(a.outcomes, b.outcomes);
  EXPECT_EQ(a.policy_after.mean(), b.policy_after.mean());
  for (std::size_t i = 0; i < a.rollouts.size(); ++i) {
    EXPECT_EQ(a.rollouts[i].reward, b.rollouts[i].reward) << "rollout " << i;
    EXPECT_EQ(a.rollouts[i].valid, b.rollouts[i].valid) << "rollout " << i;
    ASSERT_EQ(a.rollouts[i].outcomes.size(), b.rollouts[i].outcomes.size());
    for (std::size_t k = 0; k < a.rollouts[i].outcomes.size(); ++k) {
      EXPECT_EQ(a.rollouts[i].outcomes[k], b.rollouts[i].outcomes[k]) << "rollout " << i << ", outcome " << k;
    }
  }
}

// On every task (the reacher among obstacles, so that its contacts count), an iteration gives the
// same numbers whether its rollouts keep their traces or not, and add_traces gives an untraced
// iteration the traces of the traced one without changing a number: what lets a live session
// trace only the iterations a frame shows.
TEST(Learner, TracesChangeNoNumberAndCanBeAddedAfterwards) {
  const nlohmann::json reacher_with_obstacles = {
      {"obstacles", {{{"shape", "circle"}, {"center", {2.5, 0.3}}, {"radius", 0.3}}}}};
  for (const auto& [name, options] :
       std::vector<std::pair<std::string, nlohmann::json>>{{"reacher", reacher_with_obstacles},
                                                           {"table-tennis", nlohmann::json::object()},
                                                           {"puck", nlohmann::json::object()}}) {
    SCOPED_TRACE(name);
    std::shared_ptr<const Task> task = make_task(name, options);
    Learner traced(task, "reps", task->outcome_spaces().front().name, 6, 11, 0);
    Learner plain(task, "reps", task->outcome_spaces().front().name, 6, 11, 0);
    for (int i = 0; i < 2; ++i) {
      const IterationResult a = traced.step(settings(), nullptr, true);
      IterationResult b = plain.step(settings(), nullptr, false);
      EXPECT_TRUE(a.traced);
      EXPECT_FALSE(b.traced);
      EXPECT_FALSE(b.rollouts[0].trace.has_value());
      expect_same_numbers(a, b);
      add_traces(b, *task, nullptr);
      EXPECT_TRUE(b.traced);
      for (const Rollout& r : b.rollouts) EXPECT_TRUE(r.trace.has_value());
      expect_same_numbers(a, b);
    }
  }
}

}  // namespace
}  // namespace es
