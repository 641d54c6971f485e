#pragma once
#include <array>
#include <span>
#include <vector>

namespace activesurf {

using Triangle = std::array<int, 3>;

// An undirected edge with the (up to two) triangles that share it.
struct Edge {
  int v0, v1;          // v0 < v1
  int t0, t1;          // t0 traverses v0->v1 or v1->v0; t1 is the other side
};

// Connectivity of a closed, manifold, consistently oriented triangle control mesh.
// Geometry (vertex positions) lives elsewhere: the same connectivity serves every
// configuration of a cell, and the Loop basis tables are keyed on it.
//
// Construction validates the structure (see mesh_validation.hpp) and throws MeshError naming
// the offending element. Triangles are oriented counter-clockwise seen from outside.
class TriangleMesh {
 public:
  TriangleMesh(int num_vertices, std::vector<Triangle> triangles);

  int num_vertices() const { return num_vertices_; }
  int num_triangles() const { return static_cast<int>(triangles_.size()); }
  const Triangle& triangle(int t) const { return triangles_[t]; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  const std::vector<Edge>& edges() const { return edges_; }

  // One-ring neighbours of v in counter-clockwise order (seen from outside).
  std::span<const int> neighbours(int v) const;
  // Triangles around v, in the same order: triangle k spans neighbours k and k+1.
  std::span<const int> vertex_triangles(int v) const;
  int valence(int v) const { return ring_offset_[v + 1] - ring_offset_[v]; }
  bool is_regular(int v) const { return valence(v) == 6; }

  // Third vertex of the triangle that traverses the directed edge i->j, or -1 if none.
  int third_vertex(int i, int j) const;

 private:
  int num_vertices_;
  std::vector<Triangle> triangles_;
  std::vector<Edge> edges_;
  std::vector<int> ring_offset_;       // CSR offsets, size num_vertices + 1
  std::vector<int> ring_vertices_;
  std::vector<int> ring_triangles_;
};

// Triangles as files store them: 3 vertex indices per triangle, one after another.
std::vector<int> flat_triangles(const std::vector<Triangle>& triangles);
// The inverse, checked: MeshError unless the size is a multiple of 3 and every index names
// one of num_vertices vertices.
std::vector<Triangle> triangles_from_flat(const std::vector<int>& flat, int num_vertices);

}  // namespace activesurf
