#include "ui/studio/app_state.hpp"

#include <iostream>

namespace es::studio {

void Requested::settle(const Snapshot& s) {
  if (beta && *beta == s.config.update.beta) beta.reset();
  if (epsilon && *epsilon == s.config.update.epsilon) epsilon.reset();
  if (alpha && *alpha == s.alpha) alpha.reset();
  if (samples && *samples == s.config.samples) samples.reset();
  if (outcome && *outcome == s.outcome) outcome.reset();
  if (algorithm && *algorithm == s.config.algorithm) algorithm.reset();
}

AppState::AppState(ExperimentConfig config, bool start_paused, AppSettings s,
                   PictureThread::ContextFactory picture_context)
    : settings(std::move(s)), learners(config, start_paused), seed(config.seed), paused(start_paused) {
  debug_draw = std::make_unique<ui::DebugDraw>();
  if (picture_context) {
    pictures = std::make_unique<PictureThread>(std::move(picture_context));
    for (ViewCanvas* c : {&scene, &scene_3d, &outcomes, &curves, &tradeoff_canvas})
      c->use_picture_thread(pictures.get());
  }
  if (settings.rate_cap > 0) learners.set_rate_limit(settings.rate_cap);
}

std::shared_ptr<const Snapshot> AppState::shown_snapshot(int k) {
  const auto i = static_cast<std::size_t>(k);
  if (i < shown.size() && shown_sessions[i] == &learners.at(k)) return shown[i];
  return learners.view(k);
}

void AppState::message(std::string text, bool error) {
  // The log also goes to stderr so scripted runs (e2e test, bench) leave a trace.
  std::cerr << (error ? "error: " : "") << text << "\n";
  log.push_back({std::move(text), error});
  while (log.size() > 200) log.pop_front();
}

void AppState::warning(std::string text) {
  if (!log.empty() && log.back().warning && log.back().text == text) {
    ++log.back().repeats;
    return;
  }
  std::cerr << "warning: " << text << "\n";
  log.push_back({std::move(text), false, true});
  while (log.size() > 200) log.pop_front();
}

void AppState::remember(const std::string& name) {
  widgets[name] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
}

}  // namespace es::studio
