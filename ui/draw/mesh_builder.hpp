#pragma once
// Lit solids for the 3-D scenes, appended as triangles with normals to the current layer.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ui/draw/draw_list.hpp"

namespace es::ui {

void add_box(DrawList& dl, const Eigen::Vector3d& center, const Eigen::Vector3d& half_extents, Color c);
// A cylinder between a and b with hemispherical ends.
void add_capsule(DrawList& dl, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, Color c,
                 int segments = 16);
void add_sphere(DrawList& dl, const Eigen::Vector3d& center, double radius, Color c, int segments = 16);
// A flat cylinder (racket blade) centred on `pose`'s origin with its axis along local z.
void add_disc(DrawList& dl, const Eigen::Isometry3d& pose, double radius, double thickness, Color front, Color back,
              int segments = 32);

}  // namespace es::ui
