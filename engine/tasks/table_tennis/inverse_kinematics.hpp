#pragma once
// Damped least squares inverse kinematics for the racket: centre position and face normal (the
// rotation about the normal is free for a round racket, so it is projected out of the task).
#include "engine/tasks/table_tennis/robot_arm.hpp"

namespace es {

struct IkResult {
  Vec q;
  double position_error = 0.0;  // [m]
  double normal_error = 0.0;    // angle [rad]
  bool converged = false;
};

IkResult solve_racket_ik(const RobotArm& arm, const Eigen::Vector3d& centre, const Eigen::Vector3d& normal,
                         const Vec& q_start, int max_iterations = 300);

// Joint velocities that give the racket centre `velocity` with no angular velocity at q.
Vec racket_joint_velocity(const RobotArm& arm, const Vec& q, const Eigen::Vector3d& velocity);

}  // namespace es
