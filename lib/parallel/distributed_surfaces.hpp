#pragma once
// The run loop's per-frame work on distributed cells: each rank looks at her own cells'
// limit surfaces (the intersection guard, the frame's data) and the ranks combine what they
// found, so that no rank tessellates or checks every cell.
#include <set>
#include <vector>

#include "geometry/surface_intersections.hpp"
#include "parallel/distributed_system.hpp"

namespace activesurf {

// The cells whose limit surfaces this rank needs to find every crossing her own cells take
// part in: her own, and every cell whose control-point box overlaps one of theirs (a Loop
// limit surface lies in its control points' convex hull: limit points and element points are
// convex combinations of control points, so two crossing surfaces have overlapping boxes).
// One flag per cell of `whole`; the boxes from the whole state (replicated). Local.
std::vector<char> cells_near_owned(const DistributedSystem& d, const MechanicsSystem& whole, const double* state);

// The crossings each rank found (crossing_elements over the surfaces cells_near_owned marks),
// each kept only by the owner of its first cell, united on every rank: every crossing of an
// owned cell is found by her owner, so the union is empty exactly when the serial search over
// every cell finds nothing. Collective.
std::set<ElementCrossing> united_crossings(const DistributedSystem& d, const std::set<ElementCrossing>& found);

}  // namespace activesurf
