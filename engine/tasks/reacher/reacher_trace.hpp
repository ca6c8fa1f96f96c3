#pragma once
// What the renderer needs to draw a reacher rollout: plain geometry, no Box2D types.
#include <Eigen/Core>
#include <vector>

namespace es {

struct ReacherObstacle {
  enum class Shape { kCircle, kBox } shape = Shape::kCircle;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.2;                                       // circle
  Eigen::Vector2d half_extents = Eigen::Vector2d(0.2, 0.2);  // box
  double angle = 0.0;                                        // box rotation [rad]
};

struct ReacherTrace {
  double dt = 0.01;
  // joints[k] holds the positions of the base and of each link's end at step k (links + 1
  // points), the forward kinematics of that step's pose; the last are the final points the
  // outcomes are read from (Box2D's, within float rounding of the last pose's).
  std::vector<std::vector<Eigen::Vector2d>> joints;
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  std::vector<ReacherObstacle> obstacles;
  std::vector<int> contact_steps;  // steps at which some link touched an obstacle
  int outcome_joint = 3;           // index into joints[k] of the "middle joint"
};

}  // namespace es
