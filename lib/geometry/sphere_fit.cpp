#include "geometry/sphere_fit.hpp"

#include <Eigen/SparseLU>
#include <stdexcept>

#include "geometry/limit_positions.hpp"

namespace activesurf {

Eigen::Matrix3Xd fit_sphere(const TriangleMesh& mesh, const Eigen::Matrix3Xd& directions,
                            double radius, const Eigen::Vector3d& center) {
  if (!(radius > 0)) throw std::invalid_argument("sphere radius must be positive");
  if (directions.cols() != mesh.num_vertices())
    throw std::invalid_argument("fit_sphere: one direction per control vertex is required");
  Eigen::Matrix3Xd targets(3, mesh.num_vertices());
  for (int a = 0; a < mesh.num_vertices(); ++a) targets.col(a) = center + radius * directions.col(a).normalized();
  return fit_limit_points(mesh, targets);
}

Eigen::Matrix3Xd fit_limit_points(const TriangleMesh& mesh, const Eigen::Matrix3Xd& targets) {
  if (targets.cols() != mesh.num_vertices())
    throw std::invalid_argument("fit_limit_points: one target per control vertex is required");
  Eigen::SparseMatrix<double> L = limit_position_matrix(mesh);
  L.makeCompressed();
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(L);
  if (lu.info() != Eigen::Success) throw std::runtime_error("fit_limit_points: limit matrix is singular");
  const Eigen::MatrixXd X = lu.solve(Eigen::MatrixXd(targets.transpose()));
  return X.transpose();
}

}  // namespace activesurf
