#include "geometry/limit_tessellation.hpp"

#include <map>

#include "geometry/limit_positions.hpp"

namespace activesurf {
namespace {

// Edge midpoints of the reference triangle, in the order (v0 v1), (v1 v2), (v2 v0);
// corner v0 is s = (0, 0), v1 is (1, 0), v2 is (0, 1).
QuadratureRule edge_midpoints() {
  QuadratureRule r;
  r.degree = 0;  // not an integration rule: only the points are used
  r.points = {{0.5, 0.0}, {0.5, 0.5}, {0.0, 0.5}};
  r.weights = {1.0 / 3, 1.0 / 3, 1.0 / 3};
  return r;
}

}  // namespace

LimitTessellator::LimitTessellator(const TriangleMesh& mesh)
    : mesh_(mesh), midpoints_(std::make_shared<BasisTable>(mesh, edge_midpoints())) {
  std::map<std::pair<int, int>, int> edge_id;
  for (std::size_t k = 0; k < mesh.edges().size(); ++k)
    edge_id[{mesh.edges()[k].v0, mesh.edges()[k].v1}] = static_cast<int>(k);
  edge_source_.assign(mesh.edges().size(), {-1, -1});
  for (int e = 0; e < mesh.num_triangles(); ++e) {
    const Triangle& t = mesh.triangle(e);
    std::array<int, 3> ids{};
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ids[k] = edge_id.at({std::min(a, b), std::max(a, b)});
      if (edge_source_[ids[k]].first < 0) edge_source_[ids[k]] = {e, k};
    }
    element_edges_.push_back(ids);
  }
}

int LimitTessellator::num_points() const { return mesh_.num_vertices() + static_cast<int>(edge_source_.size()); }

std::vector<Triangle> LimitTessellator::triangles() const {
  std::vector<Triangle> out;
  const int nv = mesh_.num_vertices();
  for (int e = 0; e < mesh_.num_triangles(); ++e) {
    const Triangle& t = mesh_.triangle(e);
    const int m01 = nv + element_edges_[e][0], m12 = nv + element_edges_[e][1], m20 = nv + element_edges_[e][2];
    out.push_back({t[0], m01, m20});
    out.push_back({m01, t[1], m12});
    out.push_back({m20, m12, t[2]});
    out.push_back({m01, m12, m20});
  }
  return out;
}

Tessellation LimitTessellator::tessellate(const Positions& X) const {
  Tessellation out;
  const Eigen::Matrix3Xd corners = limit_positions(mesh_, X);
  for (int v = 0; v < mesh_.num_vertices(); ++v) out.vertices.push_back(corners.col(v));
  for (const auto& [e, k] : edge_source_) out.vertices.push_back(evaluate_surface_point(*midpoints_, e, k, X).x);
  out.triangles = triangles();
  return out;
}

}  // namespace activesurf
