#pragma once
// What the planar arms (the reacher, the puck's striker) share: their policy parameters, one DMP
// per joint laid out joint after joint as its B forcing weights then its goal angle,
//   theta = [w_0,0 .. w_0,B-1, g_0, w_1,0 .. w_1,B-1, g_1, ...],
// and the forward kinematics of a planar chain of links with relative joint angles.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/core/types.hpp"
#include "engine/dmp/dmp.hpp"
#include "engine/policy/gaussian.hpp"

namespace es {

struct JointDmpLayout {
  int joints = 0, basis = 0;

  int dim() const { return joints * (basis + 1); }
  // "q0.w0" .. "q0.w{B-1}", "q0.goal", "q1.w0", ...
  std::vector<std::string> names() const;
  // Independent Gaussians: the weights around 0 with `weight_std`, the goals around
  // `goal_mean` (one per joint) with `goal_std`.
  Gaussian initial_policy(const Vec& goal_mean, double goal_std, double weight_std) const;
  // theta (dim() numbers) as the DMP's weights and goals.
  DmpParameters parameters(const Vec& theta) const;
};

// The base (at the origin) and the end of each link of a planar chain: joint 0's angle is from
// the x axis, the others relative to the previous link.
std::vector<Eigen::Vector2d> planar_chain(const Vec& q, const Vec& link_lengths);

}  // namespace es
