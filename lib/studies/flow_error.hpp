#pragma once
#include <functional>

#include "geometry/surface_point.hpp"

namespace activesurf {

// Relative L2 error of the velocity field v = sum Xdot_a B_a over the limit surface against
// a reference field given at each surface point:  ||v - v*||_L2 / ||v*||_L2, both integrals
// over the discrete limit surface with the table's quadrature.
double relative_l2_velocity_error(const BasisTable& table, const Positions& X, const Positions& Xdot,
                                  const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& reference);

// The same error restricted to its low modes on a sphere about the origin: the norm of the
// projection of v - v* onto the vector spherical harmonics of degree <= max_degree (normal
// Y r, tangential grad Y and r x grad Y, orthogonal on the unit sphere with squared norms
// 1, L, L for L = A(A+1)), relative to ||v*||. Errors at the mesh scale (the curvature
// defect at extraordinary vertices) do not project onto these modes.
double relative_low_mode_velocity_error(const BasisTable& table, const Positions& X, const Positions& Xdot,
                                        const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& reference,
                                        int max_degree);

}  // namespace activesurf
