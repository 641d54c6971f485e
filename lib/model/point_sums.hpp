#pragma once
#include <Eigen/Dense>

namespace activesurf {

// What the model terms contribute at one quadrature point, before the basis spreads it onto
// the element dofs. Entries are indexed i = 6 k + r: component k (x, y, z) of the quantity that
// multiplies shape row r (B, B_1, B_2, B_11, B_12, B_22; point_variables.hpp) of every control.
// With S the 6 x K shape matrix of the point, the element residual and Jacobian blocks are
//   r(a, k)            += sum_r S(r, a) g(6 k + r)
//   J((a, k), (b, l))  += sum_{r, s} S(r, a) H(6 k + r, 6 l + s) S(s, b),
// i.e. H.block<6, 6>(6 k, 6 l) is spread by S^T (.) S. Position and velocity slots of the same
// shape row share an entry: the residual rows are dofs either way, and H already carries the
// weights alpha (derivatives in positions) and beta (in velocities) of the requested matrix
// alpha dF/dX + beta dF/dXdot. Every term adds into one PointSums, spread once per point.
struct PointSums {
  Eigen::Matrix<double, 18, 1> g;
  Eigen::Matrix<double, 18, 18> H;
  double alpha = 1, beta = 0;
  bool hessian = false;

  static constexpr int index(int component, int shape_row) { return 6 * component + shape_row; }
  void clear() {
    g.setZero();
    if (hessian) H.setZero();
  }
};

}  // namespace activesurf
