#pragma once
#include <Eigen/Dense>

#include "mesh/triangle_mesh.hpp"

namespace activesurf {

// Control points whose limit points (Loop's limit mask at every control vertex) are the
// given targets (column a for control vertex a): solves L X = targets.
Eigen::Matrix3Xd fit_limit_points(const TriangleMesh& mesh, const Eigen::Matrix3Xd& targets);

// Control points whose Loop limit surface approximates the sphere |x - center| = radius.
//
// Method (limit interpolation): each control vertex a is given a target point on the
// sphere, center + radius * d_a with d_a = directions.col(a) normalised, and the control
// points are solved from  L X = targets  where L is Loop's limit-position matrix
// (limit_positions.hpp). The limit surface then passes exactly through the targets, and
// between them deviates from the sphere by O(h^4) in position (docs/geometry-conventions.md
// reports the measured convergence of area, volume and mean curvature).
Eigen::Matrix3Xd fit_sphere(const TriangleMesh& mesh, const Eigen::Matrix3Xd& directions,
                            double radius, const Eigen::Vector3d& center = Eigen::Vector3d::Zero());

}  // namespace activesurf
