#pragma once
#include <Eigen/Dense>
#include <array>

#include "geometry/limit_tessellation.hpp"
#include "mesh/icosphere.hpp"

namespace activesurf {

// The shapes of two daughter cells (paper Sec. 3.4): the mother's limit surface (its
// tessellation, LimitTessellator) is cut by
// the plane through its volume centroid with unit normal `normal`; each daughter fills one
// half, cut back separation / 2 from the plane, so that the daughters start `separation`
// apart (the potential's optimal distance d*). Each daughter gets a fresh control mesh (the
// icosphere `daughter` at the mother's resolution) fitted to its half-shape: rays from a
// point inside the half (3/8 of its height from the cut, the half-ball's centroid) along
// the icosphere's vertex directions meet the half's boundary — the mother's limit surface
// (its tessellation) or the flat cut, where the points are spread by equal area rather than
// where the rays hit (which would crowd the middle), the points then smoothed along their
// rays — and the control points are solved so that their limit points interpolate those
// points (fit_limit_points); where that net is worse than aspect ratio 2.5, it is relaxed
// along its own limit surface (relax_control_net), which evens out the triangles where rays
// met the half at grazing angles. The half must be star-shaped from that point (true for the
// convex-ish shapes of dividing cells).
struct DivisionShapes {
  Eigen::Vector3d centroid;                  // of the mother's volume
  double cross_section = 0;                  // area of the mother's section by the plane
  std::array<Eigen::Matrix3Xd, 2> daughters;  // [0] on the side of +normal, [1] of -normal
};

DivisionShapes divide_shape(const Tessellation& mother, const Eigen::Vector3d& normal, double separation,
                            const ControlMesh& daughter);

// The normal of a division plane by Hertwig's rule (cells divide across their long axis),
// from the second moments of the volume enclosed by the mother's limit surface (its
// tessellation) about its centroid,
// eigenvalues l1 <= l2 <= l3: an elongated cell (l3 > 1.01 l2) is cut across its longest
// axis; an oblate one (l2 > 1.01 l1, a cell flattened by a contact, where the two long axes
// are the same) by a plane containing its shortest axis, oriented by `draw` (its component
// perpendicular to that axis); a round one by `draw` itself (a unit vector).
Eigen::Vector3d hertwig_normal(const Tessellation& mother, const Eigen::Vector3d& draw);

}  // namespace activesurf
