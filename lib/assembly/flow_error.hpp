#pragma once
#include <functional>

#include "geometry/surface_point.hpp"

namespace activesurf {

// Relative L2 error of the velocity field v = sum Xdot_a B_a over the limit surface against
// a reference field given at each surface point:  ||v - v*||_L2 / ||v*||_L2, both integrals
// over the discrete limit surface with the table's quadrature.
double relative_l2_velocity_error(const BasisTable& table, const Positions& X, const Positions& Xdot,
                                  const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& reference);

}  // namespace activesurf
