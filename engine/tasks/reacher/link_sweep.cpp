#include "engine/tasks/reacher/link_sweep.hpp"

#include <box2d/box2d.h>

#include <cmath>

namespace es {
namespace {

// Box2D's transform of a body placed at (cx, cy) turned by angle, as b2World::CreateBody and
// b2Body::SetTransform set it.
b2Transform body_transform(double cx, double cy, double angle) {
  b2Transform xf;
  xf.Set(b2Vec2(static_cast<float>(cx), static_cast<float>(cy)), static_cast<float>(angle));
  return xf;
}

// Link j's centre at pose k, in Box2D's floats.
b2Vec2 centre(const LinkPoses& poses, int k, int j) {
  return {static_cast<float>(poses.cx(k, j)), static_cast<float>(poses.cy(k, j))};
}

// The links as Box2D bodies, kinematic and without fixtures: what they are for here is where
// Box2D's integrator puts them after a step, and a fixture changes nothing of that.
class LinkBodies {
 public:
  LinkBodies(const LinkPoses& poses, int k, double link_length)
      : world_(b2Vec2(0.0f, 0.0f)), half_length_(static_cast<float>(0.5 * link_length)) {
    for (int j = 0; j < poses.links(); ++j) {
      b2BodyDef def;
      def.type = b2_kinematicBody;
      def.position = centre(poses, k, j);
      def.angle = static_cast<float>(poses.angle(k, j));
      links_.push_back(world_.CreateBody(&def));
    }
  }

  // Re-anchors every link on its exact pose k, then lets Box2D integrate the velocity that
  // reaches pose k + 1 in one step of dt: tracking is exact and float drift cannot build up.
  void step(const LinkPoses& poses, int k, double dt) {
    const float h = static_cast<float>(dt);
    for (int j = 0; j < poses.links(); ++j) {
      const b2Vec2 c0 = centre(poses, k, j), c1 = centre(poses, k + 1, j);
      const float a0 = static_cast<float>(poses.angle(k, j)), a1 = static_cast<float>(poses.angle(k + 1, j));
      links_[j]->SetTransform(c0, a0);
      links_[j]->SetLinearVelocity(b2Vec2((c1.x - c0.x) / h, (c1.y - c0.y) / h));
      links_[j]->SetAngularVelocity((a1 - a0) / h);
    }
    world_.Step(h, 1, 1);
  }

  // The base and the end of each link.
  std::vector<Eigen::Vector2d> points() const {
    std::vector<Eigen::Vector2d> pts;
    const b2Vec2 base = links_[0]->GetWorldPoint(b2Vec2(-half_length_, 0.0f));
    pts.emplace_back(base.x, base.y);
    for (const b2Body* link : links_) {
      const b2Vec2 e = link->GetWorldPoint(b2Vec2(half_length_, 0.0f));
      pts.emplace_back(e.x, e.y);
    }
    return pts;
  }

 private:
  b2World world_;
  float half_length_;
  std::vector<b2Body*> links_;
};

// An obstacle as Box2D's collision module sees it: its shape, its transform, its bounding box.
struct ObstacleShape {
  b2CircleShape circle;
  b2PolygonShape box;
  bool is_circle = true;
  b2Transform xf;
  b2AABB aabb;

  explicit ObstacleShape(const ReacherObstacle& o) : xf(body_transform(o.center.x(), o.center.y(), o.angle)) {
    is_circle = o.shape == ReacherObstacle::Shape::kCircle;
    if (is_circle) {
      circle.m_radius = static_cast<float>(o.radius);
    } else {
      box.SetAsBox(static_cast<float>(o.half_extents.x()), static_cast<float>(o.half_extents.y()));
    }
    shape().ComputeAABB(&aabb, xf, 0);
  }
  const b2Shape& shape() const { return is_circle ? static_cast<const b2Shape&>(circle) : box; }
};

// Whether some link overlaps some obstacle at pose k. The test is the one a world's sensor
// contact makes (b2TestOverlap, the link as shape A as the world orders the pair); the world's
// broad phase is replaced by a box test with the margin of its fat boxes, which no pair that
// overlaps can fail.
bool any_link_overlaps(const LinkPoses& poses, int k, const b2PolygonShape& link,
                       const std::vector<ObstacleShape>& obstacles) {
  for (int j = 0; j < poses.links(); ++j) {
    const b2Transform xf = body_transform(poses.cx(k, j), poses.cy(k, j), poses.angle(k, j));
    b2AABB box;
    link.ComputeAABB(&box, xf, 0);
    const b2Vec2 margin(b2_aabbExtension, b2_aabbExtension);
    box.lowerBound -= margin;
    box.upperBound += margin;
    for (const ObstacleShape& o : obstacles) {
      if (b2TestOverlap(box, o.aabb) && b2TestOverlap(&link, 0, &o.shape(), 0, xf, o.xf)) return true;
    }
  }
  return false;
}

}  // namespace

LinkPoses link_poses(const Mat& joint_position, double link_length) {
  const double L = link_length;
  const Eigen::Index S = joint_position.rows(), J = joint_position.cols();
  LinkPoses p{.angle = Mat(S, J), .cx = Mat(S, J), .cy = Mat(S, J), .px = Mat(S, J + 1), .py = Mat(S, J + 1)};
  for (Eigen::Index k = 0; k < S; ++k) {
    double a = 0.0, bx = 0.0, by = 0.0;
    p.px(k, 0) = bx;
    p.py(k, 0) = by;
    for (Eigen::Index j = 0; j < J; ++j) {
      a += joint_position(k, j);
      const double c = std::cos(a), s = std::sin(a);
      p.angle(k, j) = a;
      p.cx(k, j) = bx + 0.5 * L * c;
      p.cy(k, j) = by + 0.5 * L * s;
      bx += L * c;
      by += L * s;
      p.px(k, j + 1) = bx;
      p.py(k, j + 1) = by;
    }
  }
  return p;
}

LinkSweep sweep_links(const LinkPoses& poses, double link_length, double dt,
                      const std::vector<ReacherObstacle>& obstacles, ReacherTrace* trace) {
  const int T = poses.steps();
  LinkSweep out;

  if (!obstacles.empty()) {
    b2PolygonShape link;
    link.SetAsBox(static_cast<float>(0.5 * link_length), 0.03f);
    std::vector<ObstacleShape> shapes;
    for (const ReacherObstacle& o : obstacles) shapes.emplace_back(o);
    // A world's contacts are brought up to date at the start of its step, on the poses the links
    // were re-anchored on: the step from pose k counts what overlaps at pose k.
    for (int k = 0; k < T; ++k) {
      if (!any_link_overlaps(poses, k, link, shapes)) continue;
      ++out.contact_steps;
      if (trace) trace->contact_steps.push_back(k + 1);
    }
  }

  // Every step re-anchors the links on their exact pose, so where Box2D has them after the last
  // step depends on that step alone.
  LinkBodies bodies(poses, T > 0 ? T - 1 : 0, link_length);
  if (T > 0) bodies.step(poses, T - 1, dt);
  out.final_points = bodies.points();
  if (trace) {
    // The poses themselves, and at the end Box2D's final points: a replay ends on the outcomes.
    trace->joints.reserve(trace->joints.size() + static_cast<std::size_t>(T) + 1);
    for (int k = 0; k < T; ++k) {
      std::vector<Eigen::Vector2d>& pts = trace->joints.emplace_back();
      pts.reserve(static_cast<std::size_t>(poses.links()) + 1);
      for (int j = 0; j <= poses.links(); ++j) pts.emplace_back(poses.px(k, j), poses.py(k, j));
    }
    trace->joints.push_back(out.final_points);
  }
  return out;
}

}  // namespace es
