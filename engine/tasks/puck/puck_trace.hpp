#pragma once
// What the renderer needs to draw a puck rollout (top view of the table): plain geometry, no
// Box2D types. Every per-step array has one entry per recorded step k = 0..steps, at time k dt:
// first the arm's movement (arm_steps steps), then the puck's slide with the arm at rest.
#include <Eigen/Core>
#include <vector>

namespace es {

struct PuckTrace {
  double dt = 0.01;
  int arm_steps = 0;  // steps during which the arm moves; the arm rests at its last pose after
  // joints[k]: the base and the end of each link at step k (links + 1 points); the last point is
  // the paddle's centre.
  std::vector<std::vector<Eigen::Vector2d>> joints;
  std::vector<double> paddle_angle;                // [rad] per step: the last link's direction
  Eigen::Vector2d paddle_half_extents{0.02, 0.1};  // along the last link, across it [m]
  std::vector<Eigen::Vector2d> puck;               // the puck's centre per step
  double puck_radius = 0.05;                       // [m]
  int hit_step = -1;                               // first step the paddle touched the puck; -1: never
  Eigen::Vector2d table_lo{0, 0}, table_hi{0, 0};  // the table's walls (inner edges)
  Eigen::Vector2d goal_lo{0, 0}, goal_hi{0, 0};    // the goal region, split in thirds along y
};

}  // namespace es
