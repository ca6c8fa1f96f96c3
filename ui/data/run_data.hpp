#pragma once
// A run directory written by `empowered run` (engine/learning/experiment.hpp), read back as
// plain data for the views: summary, learning curves, the last iteration's samples and those of
// the iterations `run` recorded.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/types.hpp"
#include "engine/outcomes/outcome_density.hpp"

namespace es::ui {

// The last policy update of a trial: what the outcome density p(o) ~ exp(-mu.phi(o)/beta) needs.
// beta is the dual's, in reward units like mu (the configuration's beta times the task's beta_unit).
// The learned outcome density of the update that made these samples (engine/outcomes/outcome_density.hpp).
using LastUpdate = OutcomeDensity;

struct TrialSamples {
  int trial = 0, iteration = 0;
  Mat theta, outcome;  // N x D, N x d
  Vec reward;
  std::optional<LastUpdate> update;  // absent in run directories from before it was written
  // The final search distribution (the last iteration's set only; empty otherwise).
  Vec policy_mean;
  Mat policy_cov;
};

struct RunData {
  std::filesystem::path dir;
  nlohmann::json config;  // summary.json's "config"
  std::string task, algorithm, outcome_space;
  double beta = 0;
  std::uint64_t seed = 1;
  std::vector<std::string> curve_columns;
  std::vector<std::vector<double>> curve_rows;  // as in curves.csv
  std::vector<TrialSamples> trials;             // the last iteration's samples, one set per trial
  std::vector<TrialSamples> recorded;  // samples.json's "recorded": earlier iterations, by trial then iteration

  // "empowered, β = 1000" style label for legends.
  std::string label() const;
  int column(const std::string& name) const;  // -1 if absent
  int last_iteration() const;
  // The iterations of `trial` whose samples the run keeps, in order (the last one included).
  std::vector<int> sample_iterations(int trial) const;
};

// Throws es::InputError naming the directory or file for anything missing or malformed.
RunData load_run(const std::filesystem::path& dir);

}  // namespace es::ui
