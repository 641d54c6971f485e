#include "events/mesh_energy.hpp"

#include <cmath>

#include "model/point_variables.hpp"

namespace activesurf {

double mean_triangle_area(const TriangleMesh& mesh, const Eigen::Matrix3Xd& X) {
  double total = 0;
  for (const auto& t : mesh.triangles())
    total += 0.5 * (X.col(t[1]) - X.col(t[0])).cross(X.col(t[2]) - X.col(t[0])).norm();
  return total / mesh.num_triangles();
}

MeshEnergy mesh_energy(const TriangleMesh& mesh, const Eigen::Matrix3Xd& X, double mu, double lambda,
                       double mean_area) {
  using T = Taylor1<9>;
  MeshEnergy out;
  out.gradient = Eigen::Matrix3Xd::Zero(3, X.cols());
  for (const auto& tri : mesh.triangles()) {
    Vec3<T> p[3];
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) p[k][c] = T::variable(X(c, tri[k]), 3 * k + c);
    const Vec3<T> a = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const Vec3<T> b = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    const Vec3<T> d = {p[2][0] - p[1][0], p[2][1] - p[1][1], p[2][2] - p[1][2]};
    const Vec3<T> m = cross(a, b);
    const T area = 0.5 * sqrt(dot(m, m));
    const T I = (std::sqrt(3.0) / 2.0) * (dot(a, a) + dot(b, b) + dot(d, d)) / area;
    const T J = sqrt(area / mean_area);
    const T f = mu * I + lambda * (J - 1.0) * (J - 1.0);
    out.value += f.v;
    for (int k = 0; k < 3; ++k) out.gradient.col(tri[k]) += f.g.segment<3>(3 * k);
  }
  return out;
}

}  // namespace activesurf
