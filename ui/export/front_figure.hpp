#pragma once
// `empowered figures --sweep DIR`: fig_front.png, the reward-diversity trade-off of a sweep, from
// DIR/front.json (`empowered sweep merge`) and DIR/plan.json.
//   left   final reward against outcome entropy, one point per setting with error bars of one
//          standard deviation over its seeds on both axes; REPS (squares), MORE (triangles) and
//          Empowered Skills (circles, joined in beta order, beta written beside each point); the
//          non-dominated settings joined by a wide band; the paper's rows as hollow markers when
//          the sweep's task and outcome are those of Table I or Table II
//   right  final reward against outcome area (log scale), the same markers
//   legend in a column of its own, right of the panels, so that it covers no data
#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/sweep/sweep_plan.hpp"
#include "ui/export/figures.hpp"

namespace es::ui {

struct MeanStd {
  double mean = 0, std = 0;
};

struct FrontSetting {
  std::string algorithm;       // "reps", "more", "empowered"
  std::optional<double> beta;  // the algorithms that use it (paper units)
  std::string series;          // the setting without beta ("" when beta is its only other axis)
  MeanStd reward, outcome_entropy, outcome_area;
  bool non_dominated = false;
  int seeds = 0, seeds_done = 0;
  std::vector<std::uint64_t> ids;  // the setting's points in the plan, seeds in order
};

struct PaperRow {
  std::string label, algorithm;
  std::optional<double> beta;
  MeanStd reward, outcome_entropy;
};

struct FrontData {
  std::string title, task, outcome;
  std::string area_unit;               // e.g. "m²" (a 1-D outcome's range: its unit)
  std::vector<FrontSetting> settings;  // the settings with at least one finished seed, front.json's order
  std::vector<PaperRow> paper;         // empty when no paper table matches
  std::string paper_table;             // "Table I" / "Table II"
  int points = 0, done = 0;
};

// Reads DIR/front.json and DIR/plan.json; es::InputError naming the file for a directory that is
// not a sweep, a sweep not merged yet, a damaged front.json, or a front without a finished setting.
FrontData load_front(const std::filesystem::path& sweep_dir);
// The same from a plan and a front (merge_sweep's, in memory); `file_name` names the front in
// errors. A front without a finished setting gives no settings here (the app shows a sweep as its
// points finish).
FrontData front_data(const SweepPlan& plan, const nlohmann::json& front, const std::string& file_name);
// The paper's rows (assets/presets/reacher_table1.json, table_tennis_table2.json, built in) for a
// task and outcome; empty when neither table is of them.
std::vector<PaperRow> paper_rows(const std::string& task, const std::string& outcome, std::string* table = nullptr);

FigureFile front_figure(const FrontData& data);
// fig_front's left panel alone (reward against outcome entropy: the same markers, error bars,
// front band and beta labels) drawn into `panel`, for the app's Trade-off panel; `ring` circles
// one setting (-1: none); `paper`: the paper's rows too. Returns each setting's marker position in
// pixels (settings' order).
std::vector<Eigen::Vector2f> draw_front_panel(DrawList& dl, const FrontData& data, const Rect& panel, int ring = -1,
                                              bool paper = false);
// "10", "31.6", "3162", "1e4", "3.16e4".
std::string beta_text(double beta);

}  // namespace es::ui
