#include "engine/tasks/table_tennis/landing.hpp"

#include <algorithm>
#include <cmath>

namespace es {

LandingTracker::LandingTracker(const TableTennisOptions& o) : plane_z_(o.table_top() + o.ball_radius) {}

void LandingTracker::observe(double t, const BallState& ball, const BallContacts& contacts,
                             const Eigen::Vector3d& racket_centre) {
  if (done_) return;
  info_.last_ball = ball.position;
  if (!info_.hit) {
    info_.min_racket_distance = std::min(info_.min_racket_distance, (ball.position - racket_centre).norm());
    if (contacts.racket) {
      info_.hit = true;
      info_.hit_time = t;
      info_.hit_point = ball.position;
    }
  } else {
    info_.net |= contacts.net;
    if (has_previous_ && previous_.position.z() > plane_z_ && ball.position.z() <= plane_z_) {
      const double a = (previous_.position.z() - plane_z_) / (previous_.position.z() - ball.position.z());
      info_.landed = true;
      info_.landing_time = previous_time_ + a * (t - previous_time_);
      info_.landing_point = previous_.position + a * (ball.position - previous_.position);
      info_.landing_velocity = previous_.velocity + a * (ball.velocity - previous_.velocity);
      done_ = true;
    }
  }
  if (contacts.floor) done_ = true;
  previous_ = ball;
  previous_time_ = t;
  has_previous_ = true;
}

bool on_opponent_half(const TableTennisOptions& o, const Eigen::Vector3d& p) {
  return p.x() >= -o.half_length() && p.x() <= 0.0 && std::abs(p.y()) <= o.half_width();
}

int landing_zone(const TableTennisOptions& o, const LandingInfo& info) {
  if (!info.hit) return kZoneOut;
  if (info.net) return kZoneNet;
  if (!info.landed || !on_opponent_half(o, info.landing_point)) return kZoneOut;
  const auto cell = [](double u) { return std::clamp(static_cast<int>(u * 3.0), 0, 2); };
  const int column = cell((info.landing_point.x() + o.half_length()) / o.half_length());
  const int row = cell((info.landing_point.y() + o.half_width()) / o.table_width);
  return 3 * row + column;
}

double landing_reward(const TableTennisOptions& o, const LandingInfo& info) {
  if (!info.hit) return -info.min_racket_distance;
  const Eigen::Vector3d p = info.landed ? info.landing_point : info.last_ball;
  const double d = (p.head<2>() - o.target).norm();
  const double r = o.reward_scale / (d + o.reward_offset);
  const bool good = info.landed && !info.net && on_opponent_half(o, p);
  return good ? r : o.miss_factor * r;
}

}  // namespace es
