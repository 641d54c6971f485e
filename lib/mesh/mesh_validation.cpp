#include "mesh/mesh_validation.hpp"

#include <algorithm>
#include <cstdint>
#include <string>
#include <unordered_map>

#include "mesh/mesh_error.hpp"

namespace activesurf {
namespace {

std::string edge_name(int a, int b) {
  return "(" + std::to_string(std::min(a, b)) + ", " + std::to_string(std::max(a, b)) + ")";
}

std::int64_t key(int a, int b, int n) { return static_cast<std::int64_t>(a) * n + b; }

// Counts the connected fans of triangles around vertex v: 1 for a manifold vertex.
int count_fans(int v, const std::vector<int>& around, const std::vector<Triangle>& triangles) {
  // Two triangles around v are adjacent when they share an edge (v, w).
  std::vector<int> component(around.size(), -1);
  int fans = 0;
  for (std::size_t seed = 0; seed < around.size(); ++seed) {
    if (component[seed] >= 0) continue;
    std::vector<std::size_t> stack{seed};
    component[seed] = fans;
    while (!stack.empty()) {
      const auto cur = stack.back();
      stack.pop_back();
      const auto& tc = triangles[around[cur]];
      for (std::size_t other = 0; other < around.size(); ++other) {
        if (component[other] >= 0) continue;
        const auto& to = triangles[around[other]];
        bool share = false;
        for (int a : tc)
          for (int b : to)
            if (a == b && a != v) share = true;
        if (share) {
          component[other] = fans;
          stack.push_back(other);
        }
      }
    }
    ++fans;
  }
  return fans;
}

}  // namespace

void validate_closed_manifold(int num_vertices, const std::vector<Triangle>& triangles) {
  if (num_vertices <= 0) throw MeshError("mesh has no vertices");
  if (triangles.empty()) throw MeshError("mesh has no triangles");
  const int n = num_vertices;
  std::unordered_map<std::int64_t, int> directed;  // directed edge -> triangle
  std::unordered_map<std::int64_t, int> undirected_count;
  directed.reserve(3 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    const std::string name = "triangle " + std::to_string(t);
    for (int k = 0; k < 3; ++k) {
      if (tri[k] < 0 || tri[k] >= n)
        throw MeshError(name + " references vertex " + std::to_string(tri[k]) +
                        ", outside [0, " + std::to_string(n) + ")");
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0])
      throw MeshError(name + " is degenerate: it repeats a vertex");
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k], b = tri[(k + 1) % 3];
      if (++undirected_count[key(std::min(a, b), std::max(a, b), n)] > 2)
        throw MeshError("non-manifold edge " + edge_name(a, b) +
                        ": shared by more than two triangles (one is " + name + ")");
      auto [it, inserted] = directed.emplace(key(a, b, n), static_cast<int>(t));
      if (!inserted)
        throw MeshError("inconsistent orientation: triangles " + std::to_string(it->second) +
                        " and " + std::to_string(t) + " both traverse edge " +
                        std::to_string(a) + "->" + std::to_string(b));
    }
  }
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k], b = tri[(k + 1) % 3];
      if (!directed.count(key(b, a, n)))
        throw MeshError("mesh is not closed: edge " + edge_name(a, b) + " of triangle " +
                        std::to_string(t) + " has no neighbouring triangle");
    }
  }
  std::vector<std::vector<int>> around(n);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int v : triangles[t]) around[v].push_back(static_cast<int>(t));
  for (int v = 0; v < n; ++v) {
    if (around[v].empty())
      throw MeshError("vertex " + std::to_string(v) + " belongs to no triangle");
    const int fans = count_fans(v, around[v], triangles);
    if (fans != 1)
      throw MeshError("non-manifold vertex " + std::to_string(v) + ": its triangles form " +
                      std::to_string(fans) + " separate fans");
  }
}

void validate_loop_patches(const TriangleMesh& mesh) {
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    std::string irregular;
    int count = 0;
    for (int v : mesh.triangle(t)) {
      if (mesh.is_regular(v)) continue;
      ++count;
      irregular += (irregular.empty() ? "" : ", ") + std::string("vertex ") +
                   std::to_string(v) + " has valence " + std::to_string(mesh.valence(v));
    }
    if (count > 1)
      throw MeshError("triangle " + std::to_string(t) + " has " + std::to_string(count) +
                      " irregular vertices (" + irregular +
                      "); Loop patches allow at most one: refine the control mesh once");
  }
}

}  // namespace activesurf
