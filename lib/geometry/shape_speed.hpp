#pragma once
#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "geometry/surface_point.hpp"
#include "mesh/triangle_mesh.hpp"

namespace activesurf {

// How fast a cell's shape changes: the largest normal speed of its limit surface, over the
// limit points of the control vertices, after removing the cell's best-fitting rigid motion
// (least squares over those points: the mean velocity and the angular velocity solving
// J Ω = Σ r × v, J the points' inertia tensor about their centroid). Tangential flow of the
// cortex and of the mesh and rigid drift do not change the shape and do not count.
// `limit` is limit_position_matrix(mesh) (fixed for a mesh: callers keep it).
double shape_speed(const TriangleMesh& mesh, const Eigen::SparseMatrix<double>& limit, const Positions& X,
                   const Positions& V);

}  // namespace activesurf
