#include "mesh/loop_subdivision.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "mesh/loop_weights.hpp"

namespace activesurf {
namespace {

struct LoopRefinement {
  std::vector<Triangle> triangles;
  std::vector<std::array<int, 2>> edge_points;  // the old edge (a, b) of new vertex nv + k
};

LoopRefinement loop_refinement(const TriangleMesh& mesh) {
  LoopRefinement r;
  std::unordered_map<std::int64_t, int> edge_point;
  auto point_on = [&](int a, int b) {
    const std::int64_t key = static_cast<std::int64_t>(std::min(a, b)) << 32 | std::max(a, b);
    if (const auto it = edge_point.find(key); it != edge_point.end()) return it->second;
    const int id = mesh.num_vertices() + static_cast<int>(r.edge_points.size());
    r.edge_points.push_back({a, b});
    edge_point.emplace(key, id);
    return id;
  };
  r.triangles.reserve(4 * mesh.triangles().size());
  for (const auto& t : mesh.triangles()) {
    const int m01 = point_on(t[0], t[1]), m12 = point_on(t[1], t[2]), m20 = point_on(t[2], t[0]);
    r.triangles.push_back({t[0], m01, m20});
    r.triangles.push_back({t[1], m12, m01});
    r.triangles.push_back({t[2], m20, m12});
    r.triangles.push_back({m01, m12, m20});
  }
  return r;
}

}  // namespace

ControlMesh loop_subdivide(const ControlMesh& coarse) {
  const TriangleMesh& mesh = coarse.mesh;
  const Eigen::Matrix3Xd& X = coarse.positions;
  LoopRefinement r = loop_refinement(mesh);
  const int nv = mesh.num_vertices();
  Eigen::Matrix3Xd Y(3, nv + static_cast<Eigen::Index>(r.edge_points.size()));
  for (int v = 0; v < nv; ++v) {
    const int n = mesh.valence(v);
    const double beta = loop_vertex_beta(n);
    Eigen::Vector3d y = (1.0 - n * beta) * X.col(v);
    for (int w : mesh.neighbours(v)) y += beta * X.col(w);
    Y.col(v) = y;
  }
  for (std::size_t k = 0; k < r.edge_points.size(); ++k) {
    const auto [a, b] = r.edge_points[k];
    const int c = mesh.third_vertex(a, b), d = mesh.third_vertex(b, a);
    Y.col(nv + static_cast<Eigen::Index>(k)) = 0.375 * (X.col(a) + X.col(b)) + 0.125 * (X.col(c) + X.col(d));
  }
  return {TriangleMesh(static_cast<int>(Y.cols()), std::move(r.triangles)), std::move(Y)};
}

}  // namespace activesurf
