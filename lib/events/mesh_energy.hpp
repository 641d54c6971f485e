#pragma once
#include <Eigen/Dense>

#include "mesh/triangle_mesh.hpp"

namespace activesurf {

// The mesh-quality energy of paper Eqs. 28-29, F = sum_e mu I_e + lambda (J_e - 1)^2, on the
// control mesh, and its exact gradient with respect to the control points. The mean area
// <A> is a parameter (held fixed during one reparametrisation, so F depends on each triangle
// alone).
struct MeshEnergy {
  double value = 0;
  Eigen::Matrix3Xd gradient;
};

MeshEnergy mesh_energy(const TriangleMesh& mesh, const Eigen::Matrix3Xd& X, double mu, double lambda,
                       double mean_area);

double mean_triangle_area(const TriangleMesh& mesh, const Eigen::Matrix3Xd& X);

}  // namespace activesurf
