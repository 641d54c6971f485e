#pragma once
#include <Eigen/Dense>

#include "geometry/limit_tessellation.hpp"

namespace activesurf {

// Volume centroid of a closed, outward-oriented triangulation (signed tetrahedra from a point).
Eigen::Vector3d volume_centroid(const Tessellation& s);

// Distance along the unit direction u from o to the first triangle it crosses (infinity when
// it crosses none). A ray through an edge or a vertex hits it (the triangles are widened by
// 1e-10 in barycentric coordinates against round-off).
double ray_hit(const Tessellation& s, const Eigen::Vector3d& o, const Eigen::Vector3d& u);

// Whether every triangle of the closed triangulation faces away from o (its outward normal
// has a positive component along the direction from o): then every ray from o leaves the
// surface exactly once, i.e. the enclosed region is star-shaped from o.
bool star_shaped_from(const Tessellation& s, const Eigen::Vector3d& o);

}  // namespace activesurf
