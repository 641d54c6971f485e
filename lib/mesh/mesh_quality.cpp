#include "mesh/mesh_quality.hpp"

#include <algorithm>
#include <cmath>

namespace activesurf {

MeshQuality mesh_quality(const TriangleMesh& mesh, const Eigen::Matrix3Xd& positions) {
  const int nt = mesh.num_triangles();
  MeshQuality q;
  q.I.resize(nt);
  q.J.resize(nt);
  std::vector<double> area(nt);
  double total = 0;
  for (int t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangle(t);
    const Eigen::Vector3d a = positions.col(tri[0]), b = positions.col(tri[1]),
                          c = positions.col(tri[2]);
    area[t] = 0.5 * (b - a).cross(c - a).norm();
    total += area[t];
    const double l2 = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
    q.I[t] = std::sqrt(3.0) / 2.0 * l2 / area[t];
  }
  const double mean = total / nt;
  for (int t = 0; t < nt; ++t) q.J[t] = std::sqrt(area[t] / mean);
  q.max_I = *std::max_element(q.I.begin(), q.I.end());
  q.min_J = *std::min_element(q.J.begin(), q.J.end());
  q.max_J = *std::max_element(q.J.begin(), q.J.end());
  return q;
}

}  // namespace activesurf
