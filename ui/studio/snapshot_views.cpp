#include "ui/studio/snapshot_views.hpp"

#include "ui/studio/learner_set.hpp"

namespace es::studio {

std::string snapshot_title(const Snapshot& s) {
  return LearnerSet::label(s.config) + ": iteration " + std::to_string(s.iteration);
}

std::optional<ui::LastUpdate> last_update(const Snapshot& s) {
  if (!s.last || s.last->report.mu.size() == 0) return std::nullopt;
  return static_cast<const OutcomeDensity&>(s.last->report);
}

ui::OutcomeViewData outcome_data(const Snapshot& s) {
  ui::OutcomeViewData d;
  if (s.last && s.last->outcomes.cols() == (s.space.finite ? 1 : s.space.dim)) {
    d.points = s.last->outcomes;
    d.rewards = s.last->rewards;
  } else {
    // Switched space, no iteration in it yet: an empty view of the new space.
    d.points.resize(0, s.space.finite ? 1 : s.space.dim);
  }
  d.describe(s.space);
  if (s.last && s.last->outcomes.cols() == d.points.cols()) d.update = last_update(s);
  d.title = "outcomes: " + s.outcome;
  return d;
}

ui::CurvesData curves_data(const std::vector<std::shared_ptr<const Snapshot>>& learners) {
  ui::CurvesData data;
  for (const char* key : {"reward_mean", "policy_entropy", "outcome_entropy"}) {
    const MetricField& c = metric_field(key);
    ui::CurvesData::Metric m;
    m.column = c.key;
    m.label = c.label;
    for (const auto& s : learners) {
      ui::CurveSeries series;
      series.label = LearnerSet::label(s->config);
      for (const IterationMetrics& it : s->history) {
        series.iteration.push_back(it.iteration);
        series.mean.push_back(it.*(c.member));
        series.std.push_back(0.0);
      }
      m.runs.push_back(std::move(series));
    }
    data.metrics.push_back(std::move(m));
  }
  return data;
}

}  // namespace es::studio
