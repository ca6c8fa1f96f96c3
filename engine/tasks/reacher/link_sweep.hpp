#pragma once
// The reacher's Box2D part: its links, kinematic bodies, swept through the poses that forward
// kinematics gives for a joint trajectory, and its obstacles, dynamic sensors that report the
// steps at which a link overlaps them. Kept apart from the rollout (the movement primitive, the
// reward, the outcomes) so that `bench` can time the physics of the very rollouts a run makes.
#include <vector>

#include "engine/core/types.hpp"
#include "engine/tasks/reacher/reacher_trace.hpp"

namespace es {

// Centre and absolute angle of every link at every step: (steps + 1) x links each.
struct LinkPoses {
  Mat angle, cx, cy;
  int steps() const { return static_cast<int>(angle.rows()) - 1; }
  int links() const { return static_cast<int>(angle.cols()); }
};

// Forward kinematics of a planar chain of equal links from joint angles ((steps + 1) x links,
// joint 0 from the x axis, the others relative), the base at the origin.
LinkPoses link_poses(const Mat& joint_position, double link_length);

struct LinkSweep {
  int contact_steps = 0;
  // The base and the end of each link after the last step, read back from the Box2D bodies.
  std::vector<Eigen::Vector2d> final_points;
};

// Steps a fresh Box2D world `poses.steps()` times of `dt`, every link re-anchored on its exact
// pose before each step and given the velocity that reaches the next one. With `trace`, appends
// the points of every step (the start included) and the steps with a contact.
LinkSweep sweep_links(const LinkPoses& poses, double link_length, double dt,
                      const std::vector<ReacherObstacle>& obstacles, ReacherTrace* trace);

}  // namespace es
