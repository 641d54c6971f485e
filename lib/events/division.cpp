#include "events/division.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "geometry/limit_tessellation.hpp"
#include "geometry/sphere_fit.hpp"

namespace activesurf {
namespace {

// Volume centroid of a closed, outward-oriented triangulation (signed tetrahedra from a point).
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

// Area of the section of the closed triangulation by the plane n.(x - c) = 0: each triangle
// the plane crosses contributes the segment of the section's boundary it holds, oriented
// along n x (its normal), so the segments run counter-clockwise about n (shoelace sum).
double section_area(const Tessellation& s, const Eigen::Vector3d& c, const Eigen::Vector3d& n) {
  double twice = 0;
  for (const auto& t : s.triangles) {
    const Eigen::Vector3d p[3] = {s.vertices[t[0]], s.vertices[t[1]], s.vertices[t[2]]};
    const double h[3] = {n.dot(p[0] - c), n.dot(p[1] - c), n.dot(p[2] - c)};
    std::vector<Eigen::Vector3d> cut;
    for (int k = 0; k < 3; ++k) {
      const int l = (k + 1) % 3;
      if ((h[k] < 0) != (h[l] < 0)) cut.push_back(p[k] + h[k] / (h[k] - h[l]) * (p[l] - p[k]));
    }
    if (cut.size() != 2) continue;
    const Eigen::Vector3d along = n.cross((p[1] - p[0]).cross(p[2] - p[0]));
    const Eigen::Vector3d a = cut[0] - c, b = cut[1] - c;
    twice += (along.dot(b - a) >= 0 ? a.cross(b) : b.cross(a)).dot(n);
  }
  return 0.5 * twice;
}

// Distance along the unit direction u from o to the first triangle it crosses (Moller-Trumbore).
double ray_hit(const Tessellation& s, const Eigen::Vector3d& o, const Eigen::Vector3d& u) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : s.triangles) {
    const Eigen::Vector3d a = s.vertices[t[0]], e1 = s.vertices[t[1]] - a, e2 = s.vertices[t[2]] - a;
    const Eigen::Vector3d q = u.cross(e2);
    const double det = e1.dot(q);
    if (std::abs(det) < 1e-300) continue;
    const Eigen::Vector3d w = o - a;
    const double b1 = w.dot(q) / det;
    if (b1 < 0 || b1 > 1) continue;
    const Eigen::Vector3d r = w.cross(e1);
    const double b2 = u.dot(r) / det;
    if (b2 < 0 || b1 + b2 > 1) continue;
    const double dist = e2.dot(r) / det;
    if (dist > 0 && dist < best) best = dist;
  }
  return best;
}

}  // namespace

DivisionShapes divide_shape(const TriangleMesh& mother_mesh, const Positions& X, const Eigen::Vector3d& normal,
                            double separation, const ControlMesh& daughter) {
  if (!(normal.norm() > 0)) throw std::invalid_argument("divide_shape: the plane normal is zero");
  if (!(separation >= 0)) throw std::invalid_argument("divide_shape: the separation must be >= 0");
  const Eigen::Vector3d n = normal.normalized();
  const Tessellation surface = LimitTessellator(mother_mesh).tessellate(X);
  DivisionShapes out;
  out.centroid = volume_centroid(surface);
  out.cross_section = section_area(surface, out.centroid, n);
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d m = side == 0 ? n : Eigen::Vector3d(-n);  // towards this daughter
    double height = -std::numeric_limits<double>::infinity();
    for (const auto& v : surface.vertices) height = std::max(height, m.dot(v - out.centroid));
    height -= separation / 2;
    if (!(height > 0)) throw std::invalid_argument("divide_shape: the separation is larger than the cell");
    const Eigen::Vector3d inside = out.centroid + m * (separation / 2 + 0.375 * height);
    Eigen::Matrix3Xd targets(3, daughter.positions.cols());
    for (Eigen::Index a = 0; a < targets.cols(); ++a) {
      const Eigen::Vector3d u = daughter.positions.col(a).normalized();
      double reach = ray_hit(surface, inside, u);
      // The cut, at separation / 2 from the mother's centroid plane, bounds the rays going back.
      if (m.dot(u) < 0) reach = std::min(reach, (0.375 * height) / -m.dot(u));
      if (!std::isfinite(reach)) throw std::runtime_error("divide_shape: a ray from inside left the surface");
      targets.col(a) = inside + reach * u;
    }
    out.daughters[side] = fit_limit_points(daughter.mesh, targets);
  }
  return out;
}

}  // namespace activesurf
