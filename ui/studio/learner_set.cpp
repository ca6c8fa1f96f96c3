#include "ui/studio/learner_set.hpp"

#include <cstdio>

#include "engine/algorithms/algorithm_registry.hpp"

namespace es::studio {

LearnerSet::LearnerSet(ExperimentConfig config, bool start_paused) : paused_(start_paused) {
  learners_.push_back({make(std::move(config)), ui::series_color(0), nullptr, nullptr});
}

std::unique_ptr<LearningSession> LearnerSet::make(ExperimentConfig c) const {
  auto s = std::make_unique<LearningSession>(std::move(c), paused_);
  if (rate_ > 0) s->set_rate_limit(rate_);
  return s;
}

std::shared_ptr<const Snapshot> LearnerSet::view(int i) {
  Learner& l = learners_[static_cast<std::size_t>(i)];
  auto s = l.session->snapshot();
  if (s == l.raw) return l.shown;
  if (l.raw) retired_.push_back(l.raw);
  if (l.shown && l.shown != l.raw) retired_.push_back(l.shown);
  const auto& prev = l.shown;
  if (!s->last && prev && prev->last && s->iteration == prev->iteration && s->iteration > 0 &&
      s->outcome == prev->outcome) {
    auto merged = std::make_shared<Snapshot>(*s);
    merged->last = prev->last;
    merged->traced = prev->traced;
    l.shown = std::move(merged);
  } else {
    l.shown = s;
  }
  l.raw = std::move(s);
  return l.shown;
}

void LearnerSet::set_active(int i) {
  if (i >= 0 && i < size()) active_ = i;
}

bool LearnerSet::add(const std::string& algorithm, double beta) {
  if (size() >= kMaxLearners) return false;
  ExperimentConfig c = active_snapshot()->config;
  c.algorithm = algorithm;
  c.update.beta = beta;
  // Colours follow the position, as in the renderer's curves (series_color(index)).
  learners_.push_back({make(c), ui::series_color(size()), nullptr, nullptr});
  reset(c.seed);
  return true;
}

void LearnerSet::remove(int i) {
  if (size() <= 1 || i < 0 || i >= size()) return;
  learners_.erase(learners_.begin() + i);
  for (int k = 0; k < size(); ++k) learners_[static_cast<std::size_t>(k)].color = ui::series_color(k);
  if (active_ >= size()) active_ = size() - 1;
}

void LearnerSet::set_task(const std::string& task) {
  for (auto& l : learners_) {
    const ExperimentConfig old = l.session->snapshot()->config;
    if (old.task == task) continue;
    // The new task's paper settings (epsilon, beta, outcome space, ...), keeping what the user
    // chose that means the same on every task.
    ExperimentConfig c = ExperimentConfig::for_task(task);
    c.algorithm = old.algorithm;
    c.seed = old.seed;
    c.threads = old.threads;
    l.session.reset();  // join the old thread before starting the new one
    l.session = make(std::move(c));
    l.raw = l.shown = nullptr;
  }
}

void LearnerSet::replace_active(std::unique_ptr<LearningSession> session) {
  Learner& l = learners_[static_cast<std::size_t>(active_)];
  l.session = std::move(session);
  l.raw = l.shown = nullptr;
}

void LearnerSet::set_task_options(const nlohmann::json& options) {
  for (auto& l : learners_) l.session->set_task_options(options);
}
void LearnerSet::set_outcome(const std::string& name) {
  for (auto& l : learners_) l.session->set_outcome(name);
}
void LearnerSet::set_samples(int samples) {
  for (auto& l : learners_) l.session->set_samples(samples);
}
void LearnerSet::set_paused(bool paused) {
  paused_ = paused;
  for (auto& l : learners_) l.session->set_paused(paused);
}
void LearnerSet::set_rate_limit(double per_second) {
  rate_ = per_second;
  for (auto& l : learners_) l.session->set_rate_limit(per_second);
}
void LearnerSet::step() {
  for (auto& l : learners_) l.session->step();
}
void LearnerSet::reset(std::uint64_t seed) {
  for (auto& l : learners_) l.session->reset(seed);
}

std::string LearnerSet::label(const ExperimentConfig& c) {
  if (!find_algorithm(c.algorithm).uses_beta) return c.algorithm;
  char buf[64];
  std::snprintf(buf, sizeof buf, "empowered, \xce\xb2 = %g", c.update.beta);
  return buf;
}

}  // namespace es::studio
