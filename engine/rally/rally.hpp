#pragma once
// Rallies between the robot, playing skills from a table tennis skill library with a chooser
// (skill_chooser.hpp), and a predicting opponent (opponent.hpp).
//
// First every skill of the library, and the final policy's mean, is screened: one rollout each
// (seed mix(seed, skill)) says whether it lands on the opponent's half and in which landing-zone
// cell; the choosers see only that. Then per rally r: the chooser picks a skill; the opponent
// predicts; the skill is simulated afresh (seed mix(seed, r + screening offset), so that launcher
// noise, when the task has any, plays its part); the return is on the table when it lands on the
// opponent's half without touching the net; the opponent reaches it when, moving toward its
// prediction from the strike on, it is within reach of the landing point when the ball lands; a
// point is won when the return is on the table and not reached. The opponent then remembers the
// landing (returns on the table only) and the chooser is told the result. Rallies are sequential
// (each choice depends on the last); the screening runs on the pool, and nothing depends on the
// number of threads.
#include <Eigen/Core>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/core/thread_pool.hpp"
#include "engine/library/skill_library.hpp"
#include "engine/rally/opponent.hpp"
#include "engine/rally/skill_chooser.hpp"

namespace es {

struct RallySettings {
  int rallies = 1000;
  std::uint64_t seed = 1;
  ChooserKind chooser = ChooserKind::kAdaptive;
  OpponentOptions opponent;
  AdaptiveSettings adaptive;
};

// One simulated return, as the rally needs it.
struct ReturnResult {
  bool hit = false, landed = false, on_table = false;
  Eigen::Vector2d landing = Eigen::Vector2d::Zero();
  double flight_time = 0;  // from the strike to the landing [s]
  int cell = -1;           // landing-zone cell 0..8 on the opponent's half, -1 otherwise
};

struct RallyRecord {
  int rally = 0;
  int skill = 0;  // index into the library's skills; library.size() is the policy mean
  int cell = -1;  // the chooser's cell (adaptive), -1 otherwise
  ReturnResult ball;
  Eigen::Vector2d prediction = Eigen::Vector2d::Zero();
  Eigen::Vector2d opponent_at = Eigen::Vector2d::Zero();  // where the opponent was when the ball landed
  bool reached = false, won = false;
};

struct RallySummary {
  int rallies = 0;
  double on_table = 0;  // fraction of returns landing on the opponent's half
  double reached = 0;   // fraction of returns the opponent reached (on the table or not)
  double won = 0;       // fraction on the table and not reached: the paper's point
  int skills = 0, skills_on_table = 0;
  int distinct_skills_played = 0;
};

struct RallyResult {
  std::vector<RallyRecord> log;
  RallySummary summary;
  std::vector<ReturnResult> screening;  // per skill, then the mean
};

// A rally preset (assets/presets/opponent.json): {"opponent": {...}, "adaptive": {...}}, both
// optional, unknown keys refused; what it leaves out keeps `defaults`.
RallySettings rally_preset_from_json(const nlohmann::json& j, const std::string& context, RallySettings defaults = {});
nlohmann::json rally_preset_to_json(const RallySettings& s);

// Throws InputError unless the library is a table tennis library (any of its outcome spaces: the
// screening, not the library's outcomes, says where each skill lands).
// `on_rally` (optional) is called after each rally (progress bars).
RallyResult run_rallies(const SkillLibrary& library, const RallySettings& settings, ThreadPool* pool,
                        const std::function<void()>& on_rally = {});

nlohmann::json rally_summary_json(const RallyResult& r, const SkillLibrary& library, const RallySettings& s);
// One line per rally: rally,skill,cell,landing_x,landing_y,on_table,flight_time,prediction_x,...
std::string rally_log_csv(const RallyResult& r);

}  // namespace es
