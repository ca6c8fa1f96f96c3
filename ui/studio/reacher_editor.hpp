#pragma once
// Mouse editing of the reacher's obstacles and target, in world coordinates. Pure logic: the
// scene viewport turns mouse events into press/drag/release and sends the options this returns
// to the learners (set_task_options), which rebuild the task before their next iteration. The
// edited geometry is shown at once; the arms follow at the next iteration.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "engine/tasks/reacher/reacher_trace.hpp"
#include "ui/studio/app_settings.hpp"

namespace es::studio {

class ReacherEditor {
 public:
  static constexpr int kNone = -1, kTarget = -2;

  // Takes obstacles and target from the task's options unless an edit is in flight (dragging,
  // or a commit the session has not applied yet).
  void sync(const nlohmann::json& task_options);

  // What lies under `p` (an obstacle index, kTarget or kNone); `tolerance` in metres.
  int hit(const Eigen::Vector2d& p, double tolerance) const;
  // A left press: selects or starts dragging what is under p, or adds a shape (tool). Returns
  // new options when the press changed the task (an added obstacle).
  std::optional<nlohmann::json> press(const Eigen::Vector2d& p, SceneTool tool, double tolerance);
  void drag(const Eigen::Vector2d& p);
  // Ends a drag; new options if something moved.
  std::optional<nlohmann::json> release();
  // Deletes the selected obstacle (Delete key or right click).
  std::optional<nlohmann::json> remove(int index);
  bool dragging() const { return dragging_ != kNone; }
  int selected() const { return selected_; }
  int hovered_for_cursor(const Eigen::Vector2d& p, double tolerance) const { return hit(p, tolerance); }

  const std::vector<ReacherObstacle>& obstacles() const { return obstacles_; }
  const Eigen::Vector2d& target() const { return target_; }
  bool has_options() const { return !options_.is_null(); }

 private:
  nlohmann::json commit();

  nlohmann::json options_;                 // the task's full options, with our edits
  std::optional<nlohmann::json> pending_;  // committed, not yet seen in a snapshot
  std::vector<ReacherObstacle> obstacles_;
  Eigen::Vector2d target_ = Eigen::Vector2d(4.5, 0);
  int selected_ = kNone, dragging_ = kNone;
  Eigen::Vector2d grab_offset_ = Eigen::Vector2d::Zero();
  bool moved_ = false;
};

// JSON of one obstacle as ReacherOptions reads it.
nlohmann::json obstacle_json(const ReacherObstacle& o);
ReacherObstacle obstacle_from(const nlohmann::json& j);

}  // namespace es::studio
