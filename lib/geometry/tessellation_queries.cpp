#include "geometry/tessellation_queries.hpp"

#include <cmath>
#include <limits>

namespace activesurf {

Eigen::Vector3d volume_centroid(const Tessellation& s) {
  const Eigen::Vector3d o = s.vertices.front();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double volume = 0;
  for (const auto& t : s.triangles) {
    const Eigen::Vector3d a = s.vertices[t[0]] - o, b = s.vertices[t[1]] - o, c = s.vertices[t[2]] - o;
    const double v = a.dot(b.cross(c)) / 6;
    volume += v;
    moment += v * (a + b + c) / 4;
  }
  return o + moment / volume;
}

// Moller-Trumbore, with the triangle widened by a hair: a ray through a shared edge or vertex
// (which the icosphere directions of a cell's own mesh meet exactly, e.g. a division along an
// axis) has barycentric coordinates 0 or 1 there, and round-off can push them just outside
// every triangle that shares it; the ray then left a closed surface without a hit. Widening
// can only add a neighbour's hit at the same distance.
double ray_hit(const Tessellation& s, const Eigen::Vector3d& o, const Eigen::Vector3d& u) {
  constexpr double slack = 1e-10;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : s.triangles) {
    const Eigen::Vector3d a = s.vertices[t[0]], e1 = s.vertices[t[1]] - a, e2 = s.vertices[t[2]] - a;
    const Eigen::Vector3d q = u.cross(e2);
    const double det = e1.dot(q);
    if (std::abs(det) < 1e-300) continue;
    const Eigen::Vector3d w = o - a;
    const double b1 = w.dot(q) / det;
    if (b1 < -slack || b1 > 1 + slack) continue;
    const Eigen::Vector3d r = w.cross(e1);
    const double b2 = u.dot(r) / det;
    if (b2 < -slack || b1 + b2 > 1 + slack) continue;
    const double dist = e2.dot(r) / det;
    if (dist > 0 && dist < best) best = dist;
  }
  return best;
}

bool star_shaped_from(const Tessellation& s, const Eigen::Vector3d& o) {
  for (const auto& t : s.triangles) {
    const Eigen::Vector3d a = s.vertices[t[0]], b = s.vertices[t[1]], c = s.vertices[t[2]];
    if ((b - a).cross(c - a).dot((a + b + c) / 3 - o) <= 0) return false;
  }
  return true;
}

}  // namespace activesurf
