#pragma once
#include <Eigen/Dense>

#include "geometry/surface_point.hpp"
#include "mesh/icosphere.hpp"

namespace activesurf {

// A fresh control mesh for a cell's current limit surface, with edges of about `target_edge`.
//
// 1. The old limit surface is sampled densely: the control mesh is Loop-subdivided until its
//    edges are a quarter of the target or shorter; its limit points (which lie exactly on the
//    old limit surface) form a fine triangulation of it.
// 2. That triangulation is remeshed isotropically at twice the target (CGAL's
//    Polygon_mesh_processing::isotropic_remeshing: splits, collapses, flips towards valence 6,
//    tangential relaxation, projection back onto the fine surface).
// 3. Valences are brought into 5..7 by edge flips (the remeshing leaves a few of 4 and 8,
//    around which the control points stand off the surface in ill-shaped triangles), 7s are
//    removed where the flip turns two 5s into 6s, and the vertices relaxed: each moved to the
//    mean of its ring and back onto the fine surface.
// 4. Control points whose limit points are those vertices (fit_limit_points), then one Loop
//    subdivision step: Loop patches here allow one irregular vertex a triangle, which a
//    remeshed mesh does not give and its subdivision does. The limit surface is unchanged by
//    the step and interpolates the remeshed vertices; the subdivided net is smooth (its worst
//    aspect ratio about 1.2-1.3, a fresh icosphere's 1.13), where interpolating at the fine
//    level would sharpen the vertices' irregular spacing into ratios of 2.5.
// 5. The control points are scaled about their centroid to the old enclosed volume (Loop
//    surfaces are affine-invariant, so the volume is matched to round-off).
// Distance to the old surface: fourth order in the target edge down to ~0.2 of the radius, then
// slower (9.5e-4 of the radius at 0.14): the surface bulges beside the vertices of valence 7
// that the flips leave.
struct Remeshed {
  ControlMesh control;
  double volume_scale = 1;  // the linear scale of step 5 (1 + O(h^4))
  int flips = 0;            // of step 3
  int subdivisions = 0;     // Loop steps of the dense sample (step 1)
  int sweeps = 0;           // of relax_control_net (net_relaxation.hpp), when it made the net
};

Remeshed remesh_limit_surface(const TriangleMesh& mesh, const Positions& X, double target_edge);

// The volume the limit surface of (mesh, X) encloses, by the 6-point rule on every element:
// what a new net of a cell is matched to, whatever quadrature her model uses.
double enclosed_volume(const TriangleMesh& mesh, const Positions& X);

// Scales the control points Y about their centroid so that the limit surface encloses
// `volume` (Loop surfaces are affine-invariant: matched to round-off); returns the scale.
double scale_to_volume(const TriangleMesh& mesh, Eigen::Matrix3Xd& Y, double volume);

// Worst control-triangle aspect ratio: longest edge / (2 sqrt(3) inradius), 1 for equilateral.
double worst_aspect_ratio(const TriangleMesh& mesh, const Positions& X);

}  // namespace activesurf
