#pragma once
// What the renderer needs to draw a table tennis rollout: plain geometry, no Bullet types.
//
// Frame: x along the table towards the robot, y across, z up [m]; origin on the floor below the
// table centre. The table top is |x| <= table_length/2, |y| <= table_width/2 at z = table_height,
// the net stands at x = 0, the opponent's half (the returns' target side) is x < 0 and the
// robot hangs over x > table_length/2 (see table_tennis_options.hpp).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <utility>
#include <vector>

namespace es {

struct TableTennisTrace {
  double dt = 0.01;                        // period of the sampled paths and poses [s]
  std::vector<Eigen::Vector3d> ball_path;  // ball centre per sample, from the serve
  // Per sample: one segment (start, end) per robot link (base column, upper arm, forearm,
  // handle), for drawing as capsules.
  std::vector<std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>> link_segments;
  std::vector<Eigen::Isometry3d> racket_poses;  // racket frame per sample (centre; normal = local z)
  double racket_radius = 0.075;
  double ball_radius = 0.02;
  double table_length = 2.74, table_width = 1.525, table_height = 0.76, net_height = 0.1525;
  bool hit = false;
  double hit_time = 0.0;  // since the serve [s]
  Eigen::Vector3d hit_point = Eigen::Vector3d::Zero();
  bool landed = false;                                      // the returned ball entered the table plane
  double landing_time = 0.0;                                // since the serve [s]
  bool net = false;                                         // the returned ball touched the net
  Eigen::Vector3d landing_point = Eigen::Vector3d::Zero();  // z = table_height + ball_radius
  double landing_speed = 0.0;
  int landing_zone = 10;                             // class of the landing-zone outcome space (9: net, 10: out)
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // the reward's target point, on the table top
};

}  // namespace es
