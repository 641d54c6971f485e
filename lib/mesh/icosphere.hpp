#pragma once
#include <Eigen/Dense>

#include "mesh/triangle_mesh.hpp"

namespace activesurf {

struct ControlMesh {
  TriangleMesh mesh;
  Eigen::Matrix3Xd positions;  // column a = control vertex a
};

// Unit icosphere: the icosahedron refined `level` times (each triangle split in four, new
// positions from Loop's masks, projected onto the unit sphere); 10 * 4^level + 2 vertices,
// 12 of valence 5, all others valence 6.
// Level 0 (the bare icosahedron) has three irregular vertices per triangle and is rejected by
// Loop-patch validation; use level >= 1 for surfaces.
ControlMesh make_icosphere(int level);

}  // namespace activesurf
