#include "geometry/limit_positions.hpp"

#include <vector>

#include "subdivision/loop_patch.hpp"

namespace activesurf {

Eigen::SparseMatrix<double> limit_position_matrix(const TriangleMesh& mesh) {
  std::vector<Eigen::Triplet<double>> entries;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const int n = mesh.valence(v);
    const double chi = loop_limit_chi(n);
    entries.emplace_back(v, v, 1.0 - n * chi);
    for (int w : mesh.neighbours(v)) entries.emplace_back(v, w, chi);
  }
  Eigen::SparseMatrix<double> L(mesh.num_vertices(), mesh.num_vertices());
  L.setFromTriplets(entries.begin(), entries.end());
  return L;
}

Eigen::Matrix3Xd limit_positions(const TriangleMesh& mesh, const Positions& X) {
  return (limit_position_matrix(mesh) * X.transpose()).transpose();
}

}  // namespace activesurf
