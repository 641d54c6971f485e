#pragma once
#include <Eigen/Dense>

namespace activesurf {

// Shape data of a set of basis functions at one parametric point: column a holds
// (B_a, dB_a/ds1, dB_a/ds2, d2B_a/ds1ds1, d2B_a/ds1ds2, d2B_a/ds2ds2).
enum ShapeRow { kValue = 0, kD1 = 1, kD2 = 2, kD11 = 3, kD12 = 4, kD22 = 5 };
using RegularShape = Eigen::Matrix<double, 6, 12>;

// The 12 quartic box-spline basis functions of a regular Loop patch (all three corners of
// valence 6), in closed form (Stam 1998), at s = (s1, s2) of the element. Barycentric
// coordinates are (u, v, w) = (1 - s1 - s2, s1, s2). The element is (3, 6, 7) in the local
// numbering below, counter-clockwise, with vertex 3 at u = 1, 6 at v = 1 and 7 at w = 1:
//   2 lies across edge 3-6, 4 across edge 7-3, 10 across edge 6-7;
//   0 and 1 complete the ring of 3 (0 next to 2, 1 next to 4);
//   5 and 9 complete the ring of 6 (5 next to 2, 9 next to 10);
//   8 and 11 complete the ring of 7 (8 next to 4, 11 next to 10).
// LoopPatch (loop_patch.hpp) gathers the 12 vertices of a regular element in this order.
RegularShape box_spline_shape(const Eigen::Vector2d& s);

}  // namespace activesurf
