#pragma once
#include <Eigen/Dense>
#include <array>

#include "geometry/surface_point.hpp"
#include "mesh/icosphere.hpp"

namespace activesurf {

// The shapes of two daughter cells (paper Sec. 3.4): the mother's limit surface is cut by
// the plane through its volume centroid with unit normal `normal`; each daughter fills one
// half, cut back separation / 2 from the plane, so that the daughters start `separation`
// apart (the potential's optimal distance d*). Each daughter gets a fresh control mesh (the
// icosphere `daughter` at the mother's resolution) fitted to its half-shape: rays from a
// point inside the half (3/8 of its height from the cut, the half-ball's centroid) along
// the icosphere's vertex directions meet the half's boundary — the mother's limit surface
// (its tessellation) or the flat cut, where the points are spread by equal area rather than
// where the rays hit (which would crowd the middle: max I_e 18 instead of 8 at level 2) —
// and the control points are solved so that their
// limit points interpolate those hits (fit_limit_points). The half must be star-shaped
// from that point (true for the convex-ish shapes of dividing cells).
struct DivisionShapes {
  Eigen::Vector3d centroid;                  // of the mother's volume
  double cross_section = 0;                  // area of the mother's section by the plane
  std::array<Eigen::Matrix3Xd, 2> daughters;  // [0] on the side of +normal, [1] of -normal
};

DivisionShapes divide_shape(const TriangleMesh& mother_mesh, const Positions& X, const Eigen::Vector3d& normal,
                            double separation, const ControlMesh& daughter);

// The longest axis of the volume enclosed by the limit surface (the eigenvector of the
// largest eigenvalue of its second moments about the centroid), for Hertwig's rule (cells
// divide across their long axis), and its anisotropy lambda_max / lambda_mid - 1 (0 for a
// sphere, where the axis means nothing).
struct LongestAxis {
  Eigen::Vector3d axis;
  double anisotropy;
};
LongestAxis longest_axis(const TriangleMesh& mesh, const Positions& X);

}  // namespace activesurf
