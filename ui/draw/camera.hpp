#pragma once
// Cameras for the views. Both map world coordinates into a viewport rectangle of the frame
// and support the interactions of the app (pan, zoom, orbit).
#include <Eigen/Core>

#include "ui/draw/draw_list.hpp"

namespace es::ui {

// Orthographic 2-D camera: a world point `center` at the viewport's centre, separate scales
// per axis (equal for scenes, free for plots).
struct Camera2D {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d pixels_per_unit = Eigen::Vector2d(100, 100);
  Rect viewport{0, 0, 640, 480};

  // Shows the box [lo, hi] in `viewport`; with equal_aspect the box grows along one axis.
  static Camera2D fit(Rect viewport, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, bool equal_aspect);
  Eigen::Vector2d lo() const;  // visible world box
  Eigen::Vector2d hi() const;
  Eigen::Vector2f to_pixel(const Eigen::Vector2d& world) const;  // frame pixels
  Eigen::Vector2d to_world(const Eigen::Vector2f& pixel) const;
  // World -> clip space of the viewport (y up in the world, down on screen).
  Eigen::Matrix4f transform() const;
  void pan_pixels(const Eigen::Vector2f& delta);
  void zoom(double factor, const Eigen::Vector2f& around_pixel);
};

// Perspective camera orbiting a target point; z is up.
struct OrbitCamera {
  Eigen::Vector3d target = Eigen::Vector3d(0, 0, 0.76);
  double yaw = 0.0;    // radians about z, 0 looks along +x
  double pitch = 0.5;  // radians above the horizon
  double distance = 4.0;
  double fov_y = 0.7;  // radians
  double near_plane = 0.05, far_plane = 100.0;
  Rect viewport{0, 0, 640, 480};

  Eigen::Vector3d eye() const;
  Eigen::Matrix4f view() const;
  Eigen::Matrix4f projection() const;
  Eigen::Matrix4f transform() const { return projection() * view(); }
  // Frame pixel of a world point (for labels); z of the result is the clip-space w (< 0: behind).
  Eigen::Vector3f to_pixel(const Eigen::Vector3d& world) const;
  void orbit(double d_yaw, double d_pitch);
  void pan_pixels(const Eigen::Vector2f& delta);
  void zoom(double factor);
};

}  // namespace es::ui
