#pragma once
#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "geometry/surface_point.hpp"
#include "mesh/triangle_mesh.hpp"

namespace activesurf {

// The linear map from control points to the limit-surface points over the control
// vertices (Loop's limit mask, valid at regular and extraordinary vertices alike):
// row v has 1 - n chi(n) on v and chi(n) on each of its n neighbours.
Eigen::SparseMatrix<double> limit_position_matrix(const TriangleMesh& mesh);

Eigen::Matrix3Xd limit_positions(const TriangleMesh& mesh, const Positions& X);

}  // namespace activesurf
