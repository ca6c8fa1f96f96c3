#pragma once
// A task maps policy parameters theta to a rollout: a reward, one outcome per outcome space,
// and (on request) a trace that the renderer can draw without knowing the physics engine.
#include <any>
#include <cstdint>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "engine/core/types.hpp"
#include "engine/policy/gaussian.hpp"
#include "engine/tasks/outcome_space.hpp"

namespace es {

// The trace's type is the task's own (ReacherTrace, TableTennisTrace, ...): plain geometry that
// only the task and its pictures (ui/scenes/) know, so adding a task touches no list of them here.
// Empty when the rollout was asked for none.
using RolloutTrace = std::any;

struct Rollout {
  double reward = 0.0;
  // outcomes[s] belongs to Task::outcome_spaces()[s]; a finite space stores its class index.
  std::vector<Vec> outcomes;
  // False when the simulation went wrong (NaN, body leaving the world): reward is then the
  // task's finite penalty and `warning` says what happened.
  bool valid = true;
  std::string warning;
  RolloutTrace trace;
};

// The rollout's trace as a T; null when it has none or one of another task.
template <class T>
const T* trace_as(const Rollout& r) {
  return std::any_cast<T>(&r.trace);
}

class Task {
 public:
  virtual ~Task() = default;
  virtual std::string name() const = 0;
  virtual int parameter_dim() const = 0;
  virtual std::vector<std::string> parameter_names() const = 0;
  virtual Gaussian initial_policy() const = 0;
  virtual const std::vector<OutcomeSpace>& outcome_spaces() const = 0;
  // Must be safe to call from several threads at once. `seed` drives any task noise (e.g. the
  // ball launcher); the same theta and seed always give the same rollout.
  virtual Rollout rollout(const Vec& theta, std::uint64_t seed, bool keep_trace) const = 0;
  // The options this task was built from, with every default filled in.
  virtual nlohmann::json options() const = 0;
  // Reward units per unit of the paper's beta: the learner maximises J + beta * beta_unit * H_O,
  // so that a beta typed anywhere (flag, slider, preset, sweep) means what it means in the
  // paper's tables for this task. Each task states its value, and the measurement that fixed it,
  // in its options ("beta_unit").
  virtual double beta_unit() const = 0;

  // Index of the named outcome space; throws InputError listing the valid names.
  int outcome_index(const std::string& name) const;
};

}  // namespace es
