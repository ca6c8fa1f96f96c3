#include "ui/studio/skills_state.hpp"

#include <chrono>
#include <utility>

#include "engine/learning/learner.hpp"
#include "ui/studio/async_draw.hpp"

namespace es::studio {

void SkillsState::collect(const Snapshot& s) {
  if (!s.task) return;
  // The key is written out again only for a task object or an outcome space not seen last frame:
  // a task is immutable, and its options' JSON took 0.1 ms of every table tennis frame.
  if (s.task != keyed_task_ || s.outcome != keyed_outcome_) {
    keyed_task_ = s.task;
    keyed_outcome_ = s.outcome;
    std::string key = s.config.task + "|" + s.task->options().dump() + "|" + s.outcome;
    if (key != key_) {
      sets_.clear();
      key_ = std::move(key);
      last_iteration_ = -1;
    }
  }
  if (s.iteration < last_iteration_) {  // the learner was reset
    sets_.clear();
    last_iteration_ = -1;
  }
  if (!s.last || s.space.finite || s.iteration == last_iteration_) return;
  last_iteration_ = s.iteration;
  sets_.push_back({s.iteration, s.last->theta, s.last->outcomes, s.last->rewards});
  while (static_cast<int>(sets_.size()) > kIterations) sets_.pop_front();
}

int SkillsState::skills() const {
  int n = 0;
  for (const Set& x : sets_) n += static_cast<int>(x.theta.rows());
  return n;
}

std::optional<SkillLibrary> SkillsState::library(const Snapshot& s) const {
  if (sets_.empty() || !s.task) return std::nullopt;
  SkillLibrary l;
  l.task = s.config.task;
  l.task_options = s.task->options();
  l.outcome_space = s.outcome;
  l.algorithm = s.config.algorithm;
  l.beta = s.config.update.beta;
  l.source = "live learner";
  l.policy = s.policy;
  const Eigen::Index n = skills(), D = sets_.front().theta.cols(), d = sets_.front().outcomes.cols();
  l.theta.resize(n, D);
  l.outcome.resize(n, d);
  l.reward.resize(n);
  Eigen::Index at = 0;
  for (const Set& x : sets_) {
    const Eigen::Index k = x.theta.rows();
    l.theta.middleRows(at, k) = x.theta;
    l.outcome.middleRows(at, k) = x.outcomes;
    l.reward.segment(at, k) = x.rewards;
    l.iteration.insert(l.iteration.end(), static_cast<std::size_t>(k), x.iteration);
    at += k;
  }
  return l;
}

bool SkillsState::pick(const Snapshot& s, const Vec& target, int refine) {
  if (picking()) return false;
  auto l = library(s);
  if (!l) return false;
  std::shared_ptr<const Task> task = s.task;
  pick_job_ = std::async(std::launch::async, [l = std::move(*l), task, target, refine] {
    SelectionSettings settings;
    settings.refine = refine;
    const OutcomeReach reach(l.outcome);
    PickedSkill p;
    p.result = select_skill(task, l, reach, target, settings);
    p.rollout = task->rollout(p.result.theta, mix_seed(settings.seed, 0), true);
    p.outcome_space = l.outcome_space;
    return p;
  });
  return true;
}

bool SkillsState::play(const Snapshot& s, const RallySettings& settings) {
  if (playing()) return false;
  auto l = library(s);
  if (!l) return false;
  playing_settings_ = settings;
  rally_job_ =
      std::async(std::launch::async, [l = std::move(*l), settings] { return run_rallies(l, settings, nullptr); });
  return true;
}

std::string SkillsState::poll(double dt) {
  std::string error;
  try {
    if (job_ready(pick_job_)) picked_ = pick_job_.get();
  } catch (const std::exception& e) {
    error = std::string("picking a skill failed: ") + e.what();
  }
  try {
    if (job_ready(rally_job_)) {
      rally_ = rally_job_.get();
      rally_settings_ = playing_settings_;
      reveal_ = 0;
      revealed_ = 0;
    }
  } catch (const std::exception& e) {
    error = std::string("the rallies failed: ") + e.what();
  }
  if (rally_) {
    reveal_ = std::min<double>(static_cast<double>(rally_->log.size()), reveal_ + dt * reveal_rate);
    revealed_ = std::max(1, static_cast<int>(reveal_));
  }
  return error;
}

}  // namespace es::studio
