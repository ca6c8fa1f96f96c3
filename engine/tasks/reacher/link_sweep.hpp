#pragma once
// The reacher's Box2D part: its links, swept through the poses that forward kinematics gives for
// a joint trajectory, and its obstacles, of which it counts the steps at which a link overlaps
// one. Kept apart from the rollout (the movement primitive, the reward, the outcomes) so that
// `bench` can time the Box2D work of the very rollouts a run makes.
#include <vector>

#include "engine/core/types.hpp"
#include "engine/tasks/reacher/reacher_trace.hpp"

namespace es {

// Centre and absolute angle of every link at every step, (steps + 1) x links each, and the base
// and the end of every link, (steps + 1) x (links + 1).
struct LinkPoses {
  Mat angle, cx, cy;
  Mat px, py;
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

// The links are re-anchored on their exact pose before every step of `dt` and given the velocity
// that reaches the next one; a step's contacts are those of that pose (as a Box2D world brings its
// contacts up to date at the start of a step), tested by Box2D's collision module (b2TestOverlap,
// what a world's sensor contact calls), link against obstacle only. Because every step starts
// from an exact pose, the final points are those of a Box2D world stepped from the last pose
// alone, bit for bit those of one stepped through all of them (a test keeps that world as the
// reference). With `trace`, appends the points of every pose from the start (forward kinematics)
// up to the final points, which end it, and the steps with a contact.
// Without obstacles and without a trace, only the last two poses are read: callers may pass
// just those.
LinkSweep sweep_links(const LinkPoses& poses, double link_length, double dt,
                      const std::vector<ReacherObstacle>& obstacles, ReacherTrace* trace);

}  // namespace es
