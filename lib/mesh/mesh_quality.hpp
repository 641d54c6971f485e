#pragma once
#include <Eigen/Dense>
#include <vector>

#include "mesh/triangle_mesh.hpp"

namespace activesurf {

// Control-mesh quality measures of paper Eq. 29, per triangle e:
//   I_e = (sqrt(3)/2) (l1^2 + l2^2 + l3^2) / A_e   (= 6 for an equilateral triangle, larger
//                                                    when distorted)
//   J_e = sqrt(A_e / <A>)                          (= 1 for a triangle of average area)
// They are the trace and square-root determinant invariants of the Cauchy-Green tensor with
// respect to an equilateral reference triangle of the mean area <A>.
struct MeshQuality {
  std::vector<double> I, J;
  double max_I = 0, min_J = 0, max_J = 0;
};

MeshQuality mesh_quality(const TriangleMesh& mesh, const Eigen::Matrix3Xd& positions);

}  // namespace activesurf
