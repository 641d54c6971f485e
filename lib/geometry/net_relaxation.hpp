#pragma once
#include "geometry/remesh.hpp"

namespace activesurf {

// The worst control-triangle aspect ratio (remesh.hpp) a fresh net should not exceed (issue
// 19's bound for daughters and remeshed cells).
constexpr double kWellShapedAspectRatio = 2.5;

// A better-shaped control net of the same connectivity for the same limit surface. The limit
// points of the control vertices slide along the surface: each sweep moves every point half-way
// to the mean of its ring, the step's component along the ring's normal removed, and puts it
// back onto the surface (its closest point on DenseLimitSurface, sampled at a sixth of the
// mean control edge). Then the control points whose limit points are the slid points
// (fit_limit_points), scaled about their centroid to the old enclosed volume. Nothing is cast
// along rays, so the surface need not be star-shaped.
//
// Evenly spread points resolve a strongly curved part (a spheroid's tip, a daughter's rim) less
// well than points crowded there, so the surface changes more than the sample's chords
// (distance to an exact ellipsoid 1.1e-2, 4.1e-4, 7.1e-6 at levels 2, 3, 4): the net is
// relaxed only as far as needed. A net no worse than `good_enough` is returned as it is;
// otherwise it is relaxed in rounds of 5 sweeps until it is, or for `max_sweeps`, and the best
// net of the rounds is returned, or the old one where none is better (`sweeps` 0). Measured on
// daughters of an 8-cell aggregate at level 3: 13.1 -> 2.7 in 5 sweeps, 1.7 in 20; more sweeps
// crowd the points where the surface is most curved again (2.1 after 200), on a thin wedge's
// sharp edge after 10 (1.87 -> 2.05 in 5 sweeps, 31 in 20).
Remeshed relax_control_net(const TriangleMesh& mesh, const Positions& X, double good_enough = kWellShapedAspectRatio,
                           int max_sweeps = 20);

}  // namespace activesurf
