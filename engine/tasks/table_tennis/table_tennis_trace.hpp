#pragma once
// What the renderer needs to draw a table tennis rollout: plain geometry, no Bullet types.
// Frame: x along the table towards the robot, y across, z up; origin on the floor below the
// table centre (see table_tennis_world.hpp).
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace es {

struct TableTennisTrace {
  double dt = 0.01;                            // period of the sampled paths and poses
  std::vector<Eigen::Vector3d> ball_path;      // ball centre per sample
  // Per sample: one segment (start, end) per robot link, for drawing as capsules.
  std::vector<std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>> link_segments;
  std::vector<Eigen::Isometry3d> racket_poses;  // racket frame per sample (normal = local z)
  double racket_radius = 0.075;
  bool hit = false;
  double hit_time = 0.0;
  Eigen::Vector3d hit_point = Eigen::Vector3d::Zero();
  bool landed = false;  // the returned ball entered the table plane
  Eigen::Vector3d landing_point = Eigen::Vector3d::Zero();
  double landing_speed = 0.0;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
};

}  // namespace es
