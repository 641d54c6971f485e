#include "geometry/shape_speed.hpp"

namespace activesurf {

double shape_speed(const TriangleMesh& mesh, const Eigen::SparseMatrix<double>& limit, const Positions& X,
                   const Positions& V) {
  const Eigen::Matrix3Xd x = (limit * X.transpose()).transpose(), v = (limit * V.transpose()).transpose();
  const Eigen::Vector3d centroid = x.rowwise().mean(), mean_v = v.rowwise().mean();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    const Eigen::Vector3d r = x.col(i) - centroid;
    inertia += r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose();
    moment += r.cross(v.col(i) - mean_v);
  }
  const Eigen::Vector3d omega = inertia.ldlt().solve(moment);
  // Vertex normals of the limit points' triangulation (area weighted): the limit normal to O(h²).
  Eigen::Matrix3Xd normals = Eigen::Matrix3Xd::Zero(3, x.cols());
  for (const auto& t : mesh.triangles()) {
    const Eigen::Vector3d n = (x.col(t[1]) - x.col(t[0])).cross(x.col(t[2]) - x.col(t[0]));
    for (int k = 0; k < 3; ++k) normals.col(t[k]) += n;
  }
  double fastest = 0;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    const Eigen::Vector3d deformation = v.col(i) - mean_v - omega.cross(x.col(i) - centroid);
    fastest = std::max(fastest, std::abs(normals.col(i).normalized().dot(deformation)));
  }
  return fastest;
}

}  // namespace activesurf
