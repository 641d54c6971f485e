#include "mesh/triangle_mesh.hpp"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

#include "mesh/mesh_error.hpp"
#include "mesh/mesh_validation.hpp"

namespace activesurf {

TriangleMesh::TriangleMesh(int num_vertices, std::vector<Triangle> triangles)
    : num_vertices_(num_vertices), triangles_(std::move(triangles)) {
  validate_closed_manifold(num_vertices_, triangles_);
  const int n = num_vertices_;
  const int nt = num_triangles();

  // Edges, with both adjacent triangles; validation guarantees exactly two.
  std::unordered_map<std::int64_t, int> edge_of;
  edge_of.reserve(3 * nt / 2);
  for (int t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = triangles_[t][k], b = triangles_[t][(k + 1) % 3];
      const std::int64_t key = static_cast<std::int64_t>(std::min(a, b)) * n + std::max(a, b);
      auto [it, inserted] = edge_of.emplace(key, static_cast<int>(edges_.size()));
      if (inserted)
        edges_.push_back({std::min(a, b), std::max(a, b), t, -1});
      else
        edges_[it->second].t1 = t;
    }
  }

  // Ordered one-rings. Triangle (v, a, b) contributes the step a -> b to v's ring.
  std::vector<std::vector<std::pair<int, int>>> steps(n);  // (from neighbour, triangle)
  std::vector<std::unordered_map<int, int>> next(n);       // neighbour a -> index in steps
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const int v = triangles_[t][k];
      const int a = triangles_[t][(k + 1) % 3];
      next[v][a] = static_cast<int>(steps[v].size());
      steps[v].push_back({a, t});
    }
  ring_offset_.assign(n + 1, 0);
  for (int v = 0; v < n; ++v) ring_offset_[v + 1] = ring_offset_[v] + static_cast<int>(steps[v].size());
  ring_vertices_.resize(ring_offset_[n]);
  ring_triangles_.resize(ring_offset_[n]);
  for (int v = 0; v < n; ++v) {
    // Walk the fan: from neighbour a through triangle (v, a, b) to neighbour b.
    int idx = 0;
    for (int k = 0; k < valence(v); ++k) {
      const auto [a, t] = steps[v][idx];
      ring_vertices_[ring_offset_[v] + k] = a;
      ring_triangles_[ring_offset_[v] + k] = t;
      const auto& tri = triangles_[t];
      const int pos = static_cast<int>(std::find(tri.begin(), tri.end(), v) - tri.begin());
      idx = next[v].at(tri[(pos + 2) % 3]);
    }
  }
}

std::span<const int> TriangleMesh::neighbours(int v) const {
  return {ring_vertices_.data() + ring_offset_[v], static_cast<std::size_t>(valence(v))};
}

std::span<const int> TriangleMesh::vertex_triangles(int v) const {
  return {ring_triangles_.data() + ring_offset_[v], static_cast<std::size_t>(valence(v))};
}

int TriangleMesh::third_vertex(int i, int j) const {
  const auto ring = neighbours(i);
  const auto tris = vertex_triangles(i);
  for (std::size_t k = 0; k < ring.size(); ++k) {
    if (ring[k] != j) continue;
    const auto& tri = triangles_[tris[k]];
    const int pos = static_cast<int>(std::find(tri.begin(), tri.end(), i) - tri.begin());
    return tri[(pos + 2) % 3];
  }
  return -1;
}

std::vector<int> flat_triangles(const std::vector<Triangle>& triangles) {
  std::vector<int> out;
  out.reserve(3 * triangles.size());
  for (const Triangle& t : triangles) out.insert(out.end(), t.begin(), t.end());
  return out;
}

std::vector<Triangle> triangles_from_flat(const std::vector<int>& flat, int num_vertices) {
  if (flat.size() % 3 != 0)
    throw MeshError(std::to_string(flat.size()) + " triangle indices, not a multiple of 3");
  std::vector<Triangle> triangles(flat.size() / 3);
  for (std::size_t k = 0; k < flat.size(); ++k) {
    const int v = flat[k];
    if (v < 0 || v >= num_vertices)
      throw MeshError("triangle " + std::to_string(k / 3) + " names vertex " + std::to_string(v) + " of " +
                      std::to_string(num_vertices));
    triangles[k / 3][k % 3] = v;
  }
  return triangles;
}

}  // namespace activesurf
