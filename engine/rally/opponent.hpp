#pragma once
// A simulated table tennis opponent for the adversarial setting the paper motivates (Sec. I, V):
// a deterministic player "becomes predictable and thus more easily exploitable".
//
// It remembers the landing points of the robot's last `memory` returns that landed on its half,
// predicts the next landing point from them, and when the robot strikes the ball it starts, after
// `reaction_time`, to move in a straight line from its ready position toward the prediction at
// `speed` (stopping there). It reaches the return when, at the moment the ball lands (the flight
// time from the strike to the landing, from the simulation), the landing point is within `reach`
// of where it is. Two predictors:
//   gaussian  the mean of a Gaussian fitted to the remembered landings (its covariance is kept
//             for display); the ready position before any return was seen;
//   nn        a nearest-neighbour model of the robot's choice given its previous one: among the
//             remembered consecutive pairs (l_j, l_j+1), the `neighbours` whose l_j is nearest the
//             latest landing vote, and the prediction is the mean of their l_j+1; with fewer than
//             two remembered landings it predicts as `gaussian` does.
// Frame: the task's (x along the table towards the robot, y across, the opponent's half x < 0).
#include <Eigen/Core>
#include <deque>
#include <nlohmann/json.hpp>
#include <string>

namespace es {

enum class OpponentModel { kGaussian, kNearestNeighbour };
OpponentModel opponent_model_from_name(const std::string& name);  // "gaussian" | "nn"
std::string opponent_model_name(OpponentModel m);

struct OpponentOptions {
  OpponentModel model = OpponentModel::kGaussian;
  int memory = 20;                   // M returns remembered
  Eigen::Vector2d ready{-1.0, 0.0};  // [m], over the middle of its half
  double speed = 1.5;                // [m/s] of its paddle over the table
  double reaction_time = 0.15;       // [s] after the strike before it moves
  double reach = 0.3;                // [m] around its paddle
  int neighbours = 3;                // nn: votes

  // Reads an "opponent" object (unknown keys rejected, ranges checked); null gives the defaults.
  static OpponentOptions from_json(const nlohmann::json& j, const std::string& context);
  nlohmann::json to_json() const;
};

class Opponent {
 public:
  explicit Opponent(OpponentOptions options);

  const OpponentOptions& options() const { return options_; }
  // Its prediction of the next landing point, from what it has seen.
  Eigen::Vector2d predict() const;
  // Where it is `flight_time` seconds after the strike, having moved toward `prediction`.
  Eigen::Vector2d position_at(const Eigen::Vector2d& prediction, double flight_time) const;
  bool reaches(const Eigen::Vector2d& prediction, double flight_time, const Eigen::Vector2d& landing) const;
  // A return that landed on its half.
  void observe(const Eigen::Vector2d& landing);
  int seen() const { return static_cast<int>(history_.size()); }
  const std::deque<Eigen::Vector2d>& history() const { return history_; }

 private:
  Eigen::Vector2d mean() const;

  OpponentOptions options_;
  std::deque<Eigen::Vector2d> history_;  // oldest first, at most memory
};

}  // namespace es
