#include "engine/tasks/reacher/link_sweep.hpp"

#include <box2d/box2d.h>

#include <cmath>

namespace es {
namespace {

// Counts the contacts touching after a step. Links are kinematic and obstacles are dynamic
// sensors: Box2D only pairs bodies of which one is dynamic, and a sensor reports the overlap
// without pushing anything.
int touching_contacts(b2World& world) {
  int n = 0;
  for (b2Contact* c = world.GetContactList(); c; c = c->GetNext()) {
    if (c->IsTouching()) ++n;
  }
  return n;
}

void add_obstacle(b2World& world, const ReacherObstacle& o) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(static_cast<float>(o.center.x()), static_cast<float>(o.center.y()));
  def.angle = static_cast<float>(o.angle);
  b2Body* body = world.CreateBody(&def);
  b2FixtureDef fd;
  b2CircleShape circle;
  b2PolygonShape box;
  if (o.shape == ReacherObstacle::Shape::kCircle) {
    circle.m_radius = static_cast<float>(o.radius);
    fd.shape = &circle;
  } else {
    box.SetAsBox(static_cast<float>(o.half_extents.x()), static_cast<float>(o.half_extents.y()));
    fd.shape = &box;
  }
  fd.isSensor = true;
  body->CreateFixture(&fd);
}

}  // namespace

LinkPoses link_poses(const Mat& joint_position, double link_length) {
  const double L = link_length;
  const Eigen::Index S = joint_position.rows(), J = joint_position.cols();
  LinkPoses p{Mat(S, J), Mat(S, J), Mat(S, J)};
  for (Eigen::Index k = 0; k < S; ++k) {
    double a = 0.0, bx = 0.0, by = 0.0;
    for (Eigen::Index j = 0; j < J; ++j) {
      a += joint_position(k, j);
      const double c = std::cos(a), s = std::sin(a);
      p.angle(k, j) = a;
      p.cx(k, j) = bx + 0.5 * L * c;
      p.cy(k, j) = by + 0.5 * L * s;
      bx += L * c;
      by += L * s;
    }
  }
  return p;
}

LinkSweep sweep_links(const LinkPoses& poses, double link_length, double dt,
                      const std::vector<ReacherObstacle>& obstacles, ReacherTrace* trace) {
  const int J = poses.links(), T = poses.steps();
  const double L = link_length;
  auto link_pose = [&](int k, int link, b2Vec2& centre, float& angle) {
    centre.Set(static_cast<float>(poses.cx(k, link)), static_cast<float>(poses.cy(k, link)));
    angle = static_cast<float>(poses.angle(k, link));
  };

  b2World world(b2Vec2(0.0f, 0.0f));
  std::vector<b2Body*> links(J);
  for (int j = 0; j < J; ++j) {
    b2BodyDef def;
    def.type = b2_kinematicBody;
    link_pose(0, j, def.position, def.angle);
    links[j] = world.CreateBody(&def);
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(0.5 * L), 0.03f);
    b2FixtureDef fd;
    fd.shape = &box;
    fd.isSensor = true;
    links[j]->CreateFixture(&fd);
  }
  for (const auto& o : obstacles) add_obstacle(world, o);

  auto points = [&] {
    std::vector<Eigen::Vector2d> pts;
    const b2Vec2 base = links[0]->GetWorldPoint(b2Vec2(static_cast<float>(-0.5 * L), 0.0f));
    pts.emplace_back(base.x, base.y);
    for (int j = 0; j < J; ++j) {
      const b2Vec2 e = links[j]->GetWorldPoint(b2Vec2(static_cast<float>(0.5 * L), 0.0f));
      pts.emplace_back(e.x, e.y);
    }
    return pts;
  };
  if (trace) trace->joints.push_back(points());

  LinkSweep out;
  for (int k = 0; k < T; ++k) {
    for (int j = 0; j < J; ++j) {
      b2Vec2 c0, c1;
      float a0, a1;
      link_pose(k, j, c0, a0);
      link_pose(k + 1, j, c1, a1);
      // Re-anchor on the exact pose, then let Box2D integrate the velocity that reaches the
      // next pose in one step: tracking is exact and float drift cannot build up.
      links[j]->SetTransform(c0, a0);
      links[j]->SetLinearVelocity(
          b2Vec2((c1.x - c0.x) / static_cast<float>(dt), (c1.y - c0.y) / static_cast<float>(dt)));
      links[j]->SetAngularVelocity((a1 - a0) / static_cast<float>(dt));
    }
    world.Step(static_cast<float>(dt), 1, 1);
    if (touching_contacts(world) > 0) {
      ++out.contact_steps;
      if (trace) trace->contact_steps.push_back(k + 1);
    }
    if (trace) trace->joints.push_back(points());
  }
  out.final_points = points();
  return out;
}

}  // namespace es
