#pragma once
#include <Eigen/Dense>
#include <functional>
#include <optional>

#include "geometry/limit_tessellation.hpp"
#include "geometry/remesh.hpp"
#include "mesh/icosphere.hpp"

namespace activesurf {

// Laplacian smoothing of points on a surface seen from a point inside it: `sweeps` times,
// every point moves halfway to the mean of its ring in `mesh` and back onto the surface along
// the ray from the inside point (`boundary` maps a unit direction to where that ray leaves the
// surface). Evens out points that rays along fixed directions crowd or stretch where the
// surface is seen at grazing angles.
Eigen::Matrix3Xd smooth_along_rays(const TriangleMesh& mesh, Eigen::Matrix3Xd points, const Eigen::Vector3d& inside,
                                   const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& boundary, int sweeps);

// A fresh control net of the connectivity of `sphere` (an icosphere: the cell's own level)
// for the limit surface of (mesh, X), when that surface is star-shaped from its volume
// centroid (nullopt otherwise): the rays from the centroid along the icosphere's vertex
// directions meet the surface, the points are smoothed along their rays (20 sweeps, as for a
// daughter), the control points solved so that their limit points interpolate them
// (fit_limit_points), and scaled about their centroid to the old volume. The net keeps the
// level's vertex count (remesh_limit_surface's has ~4x); its quality is measured in
// docs/user-guide.md (Remeshing).
std::optional<Remeshed> refit_star_shaped(const TriangleMesh& mesh, const Positions& X, const ControlMesh& sphere);

}  // namespace activesurf
