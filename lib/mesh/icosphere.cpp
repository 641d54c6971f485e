#include "mesh/icosphere.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "mesh/loop_subdivision.hpp"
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

  Eigen::Matrix3Xd corners(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) corners.col(static_cast<Eigen::Index>(i)) = points[i];
  ControlMesh sphere{TriangleMesh(static_cast<int>(points.size()), std::move(tris)), std::move(corners)};
  // Each level is a Loop subdivision step projected radially onto the sphere. Both maps are
  // smooth, so the control net samples a smooth parametrisation of the sphere. (Plain edge
  // midpoints leave kinks along the icosahedron's edges: the limit surface then has an O(1)
  // mean-curvature error along them that never converges, see docs/geometry-conventions.md.)
  for (int l = 0; l < level; ++l) {
    sphere = loop_subdivide(sphere);
    sphere.positions.colwise().normalize();
  }
  return sphere;
}

}  // namespace activesurf
