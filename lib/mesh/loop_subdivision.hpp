#pragma once
#include "mesh/icosphere.hpp"

namespace activesurf {

// One step of Loop subdivision: every triangle split in four (the edge points numbered after the
// old vertices, in the order the triangles first meet their edges), old vertices moved by
// Loop's vertex rule, edge points placed by the edge rule (3/8, 3/8, 1/8, 1/8). The limit
// surface is unchanged, so the refined mesh's limit points lie on the coarse mesh's limit
// surface, four times as dense.
ControlMesh loop_subdivide(const ControlMesh& coarse);

}  // namespace activesurf
