#pragma once
#include <Eigen/Dense>
#include <span>

#include "subdivision/basis_table.hpp"

namespace activesurf {

using Positions = Eigen::Ref<const Eigen::Matrix3Xd>;  // column a = control vertex a
using ShapeView = Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic>>;

// Differential geometry of the limit surface at one parametric point of one element.
// Conventions (docs/geometry-conventions.md): e_i = dX/ds^i; n = e_1 x e_2 / |e_1 x e_2|,
// outward for counter-clockwise triangles; C_ij = -n . d_i e_j, so H = g^ij C_ij = 2/R > 0
// on a sphere of radius R; dS = |e_1 x e_2| ds^1 ds^2.
struct SurfacePoint {
  Eigen::Vector3d x, e1, e2;
  Eigen::Vector3d e11, e12, e22;  // d_i e_j (e12 = e21)
  Eigen::Vector3d n;
  Eigen::Matrix2d g, ginv, C;
  double H = 0;         // mean curvature as the trace C_k^k
  double jacobian = 0;  // |e_1 x e_2|
};

SurfacePoint evaluate_surface_point(const ShapeView& shape, std::span<const int> controls,
                                    const Positions& X);

inline SurfacePoint evaluate_surface_point(const BasisTable& table, int e, int q,
                                           const Positions& X) {
  return evaluate_surface_point(table.shape_matrix(e, q), table.controls(e), X);
}

}  // namespace activesurf
