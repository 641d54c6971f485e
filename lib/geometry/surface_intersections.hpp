#pragma once
#include <array>
#include <set>
#include <vector>

#include "geometry/limit_tessellation.hpp"

namespace activesurf {

// A triangle of cell a crossing a triangle of cell b (a == b: a self-intersection).
struct SurfaceIntersection {
  int cell_a, triangle_a, cell_b, triangle_b;
};

// Intersecting triangle pairs among the cells' tessellations: between distinct cells, and
// within a cell between triangles that share no vertex. Candidates come from a uniform
// spatial hash with the size of the largest triangle (cost linear in the number of
// triangles); each candidate is decided exactly by segment-triangle tests. Coplanar
// overlaps (measure zero for curved surfaces) are not reported. Stops after max_reported.
// `involving` (one flag per cell, empty for all): only pairs with a flagged cell are decided,
// so that a search over a process's own cells and their neighbours is not spent (nor its
// max_reported filled) on crossings between neighbours, which their own processes find.
std::vector<SurfaceIntersection> find_surface_intersections(const std::vector<Tessellation>& cells,
                                                            std::size_t max_reported = 8,
                                                            const std::vector<char>& involving = {});

// The same as crossing control elements of LimitTessellator tessellations (triangle t lies
// in element t / 4): (cell a, element, cell b, element) with (a, element) <= (b, element),
// each pair once, from the first max_reported crossing triangle pairs found. A cell whose
// tessellation is empty takes no part.
using ElementCrossing = std::array<int, 4>;
std::set<ElementCrossing> crossing_elements(const std::vector<Tessellation>& cells, std::size_t max_reported = 16,
                                            const std::vector<char>& involving = {});

// Whether two triangles cross (an edge of one passes through the other); coplanar pairs
// count as not crossing.
bool triangles_cross(const std::array<Eigen::Vector3d, 3>& a, const std::array<Eigen::Vector3d, 3>& b);

}  // namespace activesurf
