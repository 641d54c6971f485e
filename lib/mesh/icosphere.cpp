#include "mesh/icosphere.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "mesh/loop_weights.hpp"
#include "mesh/mesh_error.hpp"

namespace activesurf {

ControlMesh make_icosphere(int level) {
  if (level < 0 || level > 9)
    throw MeshError("icosphere level must be in [0, 9], got " + std::to_string(level));
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> points = {
      {-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
      {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
      {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
  for (auto& p : points) p.normalize();
  // Counter-clockwise seen from outside.
  std::vector<Triangle> tris = {
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
      {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
      {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
      {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};

  // Each level splits every triangle in four; new positions come from Loop's masks applied
  // to the previous level and are then projected radially onto the sphere. Both maps are
  // smooth, so the control net samples a smooth parametrisation of the sphere. (Plain edge
  // midpoints leave kinks along the icosahedron's edges: the limit surface then has an O(1)
  // mean-curvature error along them that never converges, see docs/geometry-conventions.md.)
  for (int l = 0; l < level; ++l) {
    const TriangleMesh coarse(static_cast<int>(points.size()), tris);
    std::vector<Eigen::Vector3d> next(points.size());
    for (int v = 0; v < coarse.num_vertices(); ++v) {
      const int n = coarse.valence(v);
      const double beta = loop_vertex_beta(n);
      next[v] = (1.0 - n * beta) * points[v];
      for (int w : coarse.neighbours(v)) next[v] += beta * points[w];
    }
    std::unordered_map<std::int64_t, int> midpoint;
    auto mid = [&](int a, int b) {
      const std::int64_t k = static_cast<std::int64_t>(std::min(a, b)) << 32 | std::max(a, b);
      auto it = midpoint.find(k);
      if (it != midpoint.end()) return it->second;
      const int c = coarse.third_vertex(a, b), d = coarse.third_vertex(b, a);
      next.push_back(0.375 * (points[a] + points[b]) + 0.125 * (points[c] + points[d]));
      const int id = static_cast<int>(next.size()) - 1;
      midpoint.emplace(k, id);
      return id;
    };
    std::vector<Triangle> refined;
    refined.reserve(4 * tris.size());
    for (const auto& t : tris) {
      const int m01 = mid(t[0], t[1]), m12 = mid(t[1], t[2]), m20 = mid(t[2], t[0]);
      refined.push_back({t[0], m01, m20});
      refined.push_back({t[1], m12, m01});
      refined.push_back({t[2], m20, m12});
      refined.push_back({m01, m12, m20});
    }
    tris = std::move(refined);
    for (auto& p : next) p.normalize();
    points = std::move(next);
  }

  Eigen::Matrix3Xd positions(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) positions.col(static_cast<Eigen::Index>(i)) = points[i];
  return {TriangleMesh(static_cast<int>(points.size()), std::move(tris)), std::move(positions)};
}

}  // namespace activesurf
