#pragma once
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "geometry/surface_point.hpp"
#include "mesh/triangle_mesh.hpp"

namespace activesurf {

// A triangulation of the Loop limit surface: its vertices are limit points, one per control
// vertex (Loop's limit mask) and one per control edge (the edge midpoint s = 1/2 of the
// element's parametrisation); every control triangle becomes four flat triangles. The limit
// surface is C0 across elements, so the tessellation is watertight. Its distance to the
// limit surface is O(h^2 |C|) (about 1e-3 for a level-3 unit sphere).
struct Tessellation {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Triangle> triangles;  // counter-clockwise from outside, like the control mesh
};

class LimitTessellator {
 public:
  explicit LimitTessellator(const TriangleMesh& mesh);
  Tessellation tessellate(const Positions& X) const;
  // What every tessellation of this mesh has in common, without positions: its point count
  // (the control vertices' limit points, then the edge midpoints') and triangles.
  int num_points() const;
  std::vector<Triangle> triangles() const;

 private:
  const TriangleMesh& mesh_;
  std::shared_ptr<const BasisTable> midpoints_;  // the three edge midpoints of every element
  std::vector<std::array<int, 3>> element_edges_;  // edge (v0 v1), (v1 v2), (v2 v0) of every element
  std::vector<std::pair<int, int>> edge_source_;   // (element, midpoint) that evaluates each edge
};

}  // namespace activesurf
