#pragma once
#include <Eigen/Dense>

#include "geometry/limit_tessellation.hpp"

namespace activesurf {

// The material coordinates of new control points `points` (a daughter's, a remeshed cell's),
// taken from the nearest limit point of the old surface: `surface` is the old limit surface
// tessellated, `material` the old material coordinates tessellated the same way (the
// tessellation is linear in the control points, so it gives the material coordinates of the
// same limit points). Directions only (a pattern lives on the unit sphere): normalised.
Eigen::Matrix3Xd nearest_material(const Tessellation& surface, const Tessellation& material,
                                  const Eigen::Matrix3Xd& points);

}  // namespace activesurf
