#include "engine/tasks/planar_arm.hpp"

#include <cmath>

namespace es {

std::vector<std::string> JointDmpLayout::names() const {
  std::vector<std::string> out;
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict, PR 105329) on "literal" + string.
  for (int j = 0; j < joints; ++j) {
    std::string joint = "q";
    joint += std::to_string(j);
    for (int b = 0; b < basis; ++b) out.push_back(joint + ".w" + std::to_string(b));
    out.push_back(joint + ".goal");
  }
  return out;
}

Gaussian JointDmpLayout::initial_policy(const Vec& goal_mean, double goal_std, double weight_std) const {
  const int B = basis;
  Vec mean = Vec::Zero(dim()), var(dim());
  for (int j = 0; j < joints; ++j) {
    for (int b = 0; b < B; ++b) var[j * (B + 1) + b] = weight_std * weight_std;
    mean[j * (B + 1) + B] = goal_mean[j];
    var[j * (B + 1) + B] = goal_std * goal_std;
  }
  return Gaussian(mean, var.asDiagonal());
}

DmpParameters JointDmpLayout::parameters(const Vec& theta) const {
  const int B = basis;
  DmpParameters p;
  p.weights.resize(joints, B);
  p.goal.resize(joints);
  for (int j = 0; j < joints; ++j) {
    p.weights.row(j) = theta.segment(j * (B + 1), B).transpose();
    p.goal[j] = theta[j * (B + 1) + B];
  }
  return p;
}

std::vector<Eigen::Vector2d> planar_chain(const Vec& q, const Vec& link_lengths) {
  std::vector<Eigen::Vector2d> pts{Eigen::Vector2d::Zero()};
  double angle = 0.0;
  for (Eigen::Index j = 0; j < link_lengths.size(); ++j) {
    angle += q[j];
    pts.push_back(pts.back() + link_lengths[j] * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  return pts;
}

}  // namespace es
