#pragma once
#include <vector>

#include "geometry/contact_search.hpp"
#include "mesh/triangle_mesh.hpp"

namespace activesurf {

// Element pairs (e < f, returned as {cell, e, cell, f}) of one cell's own surface that come
// within `radius` of each other although they lie far apart along the surface: where a
// surface folds onto itself. A pair is left out when some points of the two could be closer
// than `geodesic_exclusion` along the surface: the distance along the graph of elements
// sharing a vertex (between the centres of their interaction points, on the limit surface)
// minus both elements' ball radii. The graph distance approximates the distance along the
// surface (its zig-zag makes it longer, its chords shorter): the exclusion needs a margin.
std::vector<ElementPair> find_self_contact_pairs(int cell, const CellSurface& surface, const TriangleMesh& mesh,
                                                 double radius, double geodesic_exclusion);

// The same with every point pair tested (the reference for tests).
std::vector<ElementPair> find_self_contact_pairs_brute_force(int cell, const CellSurface& surface,
                                                             const TriangleMesh& mesh, double radius,
                                                             double geodesic_exclusion);

}  // namespace activesurf
