#pragma once
#include <vector>

#include "mesh/triangle_mesh.hpp"

namespace activesurf {

// Structural checks on a raw triangle list: indices in range, no degenerate triangle, every
// edge shared by exactly two triangles traversing it in opposite directions (closed,
// manifold, consistently oriented), every vertex used and surrounded by a single fan.
// Throws MeshError naming the first offending element.
void validate_closed_manifold(int num_vertices, const std::vector<Triangle>& triangles);

// Loop patches are evaluated with at most one extraordinary (valence != 6) vertex per
// triangle. Throws MeshError naming the first triangle with two or more.
void validate_loop_patches(const TriangleMesh& mesh);

}  // namespace activesurf
