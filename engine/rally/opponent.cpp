#include "engine/rally/opponent.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/core/json_options.hpp"
#include "engine/core/limits.hpp"

namespace es {

OpponentModel opponent_model_from_name(const std::string& name) {
  if (name == "gaussian") return OpponentModel::kGaussian;
  if (name == "nn") return OpponentModel::kNearestNeighbour;
  throw InputError("unknown opponent '" + name + "' (known: gaussian, nn)");
}

std::string opponent_model_name(OpponentModel m) {
  return m == OpponentModel::kGaussian ? "gaussian" : "nn";
}

OpponentOptions OpponentOptions::from_json(const nlohmann::json& j, const std::string& context) {
  OpponentOptions o;
  OptionReader r(j, context);
  o.model = opponent_model_from_name(r.string("model", opponent_model_name(o.model)));
  o.memory = r.integer("memory", o.memory, 1, limits::kMaxOpponentMemory);
  const Vec ready = r.vector_in("ready", Vec(o.ready), 2, -10.0, 10.0);
  o.ready = ready;
  o.speed = r.in_range("speed", o.speed, 0.0, 100.0);
  o.reaction_time = r.in_range("reaction_time", o.reaction_time, 0.0, 10.0);
  o.reach = r.in_range("reach", o.reach, 0.0, 10.0);
  o.neighbours = r.integer("neighbours", o.neighbours, 1, limits::kMaxOpponentMemory);
  r.finish();
  return o;
}

nlohmann::json OpponentOptions::to_json() const {
  return {
      {"model", opponent_model_name(model)}, {"memory", memory}, {"ready", {ready.x(), ready.y()}}, {"speed", speed},
      {"reaction_time", reaction_time},      {"reach", reach},   {"neighbours", neighbours}};
}

Opponent::Opponent(OpponentOptions options) : options_(std::move(options)) {}

Eigen::Vector2d Opponent::mean() const {
  if (history_.empty()) return options_.ready;
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (const auto& h : history_) m += h;
  return m / static_cast<double>(history_.size());
}

Eigen::Vector2d Opponent::predict() const {
  if (options_.model == OpponentModel::kGaussian || history_.size() < 2) return mean();
  // Pairs (history_[j], history_[j + 1]); the latest landing is history_.back().
  const Eigen::Vector2d& latest = history_.back();
  std::vector<std::size_t> pairs(history_.size() - 1);
  std::iota(pairs.begin(), pairs.end(), 0);
  const auto k = std::min<std::size_t>(static_cast<std::size_t>(options_.neighbours), pairs.size());
  // Ties go to the more recent pair: the sort is stable over j descending.
  std::reverse(pairs.begin(), pairs.end());
  std::stable_sort(pairs.begin(), pairs.end(), [&](std::size_t a, std::size_t b) {
    return (history_[a] - latest).squaredNorm() < (history_[b] - latest).squaredNorm();
  });
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < k; ++i) p += history_[pairs[i] + 1];
  return p / static_cast<double>(k);
}

Eigen::Vector2d Opponent::position_at(const Eigen::Vector2d& prediction, double flight_time) const {
  const Eigen::Vector2d to = prediction - options_.ready;
  const double distance = to.norm();
  const double travelled = std::min(distance, options_.speed * std::max(0.0, flight_time - options_.reaction_time));
  if (distance == 0) return options_.ready;
  return options_.ready + to * (travelled / distance);
}

bool Opponent::reaches(const Eigen::Vector2d& prediction, double flight_time, const Eigen::Vector2d& landing) const {
  return (position_at(prediction, flight_time) - landing).norm() <= options_.reach;
}

void Opponent::observe(const Eigen::Vector2d& landing) {
  history_.push_back(landing);
  while (static_cast<int>(history_.size()) > options_.memory) history_.pop_front();
}

}  // namespace es
