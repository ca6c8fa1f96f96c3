#include "ui/studio/reacher_editor.hpp"

#include <cmath>

#include "engine/tasks/reacher/reacher_task.hpp"

namespace es::studio {

nlohmann::json obstacle_json(const ReacherObstacle& o) {
  return obstacle_to_json(o);
}

ReacherObstacle obstacle_from(const nlohmann::json& j) {
  return obstacle_from_json(j, "reacher obstacle");
}

namespace {
bool same_geometry(const nlohmann::json& a, const nlohmann::json& b) {
  return a.value("obstacles", nlohmann::json::array()) == b.value("obstacles", nlohmann::json::array()) &&
         a.value("target", nlohmann::json()) == b.value("target", nlohmann::json());
}
}  // namespace

void ReacherEditor::sync(const nlohmann::json& task_options) {
  if (dragging()) return;
  if (pending_) {
    if (!same_geometry(*pending_, task_options)) return;  // our edit is still on its way
    pending_.reset();
  }
  if (options_ == task_options) return;
  options_ = task_options;
  obstacles_.clear();
  for (const auto& j : options_.value("obstacles", nlohmann::json::array())) obstacles_.push_back(obstacle_from(j));
  if (options_.contains("target"))
    target_ = {options_["target"].at(0).get<double>(), options_["target"].at(1).get<double>()};
  if (selected_ >= static_cast<int>(obstacles_.size())) selected_ = kNone;
}

int ReacherEditor::hit(const Eigen::Vector2d& p, double tol) const {
  if ((p - target_).norm() < 0.12 + tol) return kTarget;
  // Last drawn is on top: search backwards.
  for (int i = static_cast<int>(obstacles_.size()) - 1; i >= 0; --i) {
    const ReacherObstacle& o = obstacles_[static_cast<std::size_t>(i)];
    const Eigen::Vector2d d = p - o.center;
    if (o.shape == ReacherObstacle::Shape::kCircle) {
      if (d.norm() < o.radius + tol) return i;
    } else {
      const double c = std::cos(-o.angle), s = std::sin(-o.angle);
      const Eigen::Vector2d local(c * d.x() - s * d.y(), s * d.x() + c * d.y());
      if (std::abs(local.x()) < o.half_extents.x() + tol && std::abs(local.y()) < o.half_extents.y() + tol) return i;
    }
  }
  return kNone;
}

std::optional<nlohmann::json> ReacherEditor::press(const Eigen::Vector2d& p, SceneTool tool, double tol) {
  if (!has_options()) return std::nullopt;
  moved_ = false;
  if (tool == SceneTool::kAddCircle || tool == SceneTool::kAddBox) {
    ReacherObstacle o;
    o.shape = tool == SceneTool::kAddBox ? ReacherObstacle::Shape::kBox : ReacherObstacle::Shape::kCircle;
    o.center = p;
    o.radius = 0.25;
    o.half_extents = {0.25, 0.15};
    obstacles_.push_back(o);
    selected_ = static_cast<int>(obstacles_.size()) - 1;
    return commit();
  }
  if (tool == SceneTool::kMoveTarget) {
    target_ = p;
    selected_ = kNone;
    dragging_ = kTarget;
    grab_offset_.setZero();
    moved_ = true;
    return std::nullopt;
  }
  const int h = hit(p, tol);
  selected_ = h >= 0 ? h : kNone;
  dragging_ = h;
  if (h >= 0) grab_offset_ = obstacles_[static_cast<std::size_t>(h)].center - p;
  if (h == kTarget) grab_offset_ = target_ - p;
  return std::nullopt;
}

void ReacherEditor::drag(const Eigen::Vector2d& p) {
  if (dragging_ == kTarget) {
    target_ = p + grab_offset_;
    moved_ = true;
  } else if (dragging_ >= 0) {
    obstacles_[static_cast<std::size_t>(dragging_)].center = p + grab_offset_;
    moved_ = true;
  }
}

std::optional<nlohmann::json> ReacherEditor::release() {
  const bool was = dragging();
  dragging_ = kNone;
  if (!was || !moved_) return std::nullopt;
  moved_ = false;
  return commit();
}

std::optional<nlohmann::json> ReacherEditor::remove(int index) {
  if (index < 0 || index >= static_cast<int>(obstacles_.size())) return std::nullopt;
  obstacles_.erase(obstacles_.begin() + index);
  selected_ = kNone;
  dragging_ = kNone;
  return commit();
}

nlohmann::json ReacherEditor::commit() {
  nlohmann::json obs = nlohmann::json::array();
  for (const auto& o : obstacles_) obs.push_back(obstacle_json(o));
  options_["obstacles"] = obs;
  options_["target"] = {target_.x(), target_.y()};
  pending_ = options_;
  return options_;
}

}  // namespace es::studio
