#include "events/division.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "geometry/net_relaxation.hpp"
#include "geometry/sphere_fit.hpp"
#include "geometry/star_refit.hpp"
#include "geometry/tessellation_queries.hpp"

namespace activesurf {
namespace {

constexpr int kSmoothingSweeps = 20;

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

}  // namespace

DivisionShapes divide_shape(const Tessellation& surface, const Eigen::Vector3d& normal, double separation,
                            const ControlMesh& daughter) {
  if (!(normal.norm() > 0)) throw std::invalid_argument("divide_shape: the plane normal is zero");
  if (!(separation >= 0)) throw std::invalid_argument("divide_shape: the separation must be >= 0");
  const Eigen::Vector3d n = normal.normalized();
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
    const double h = 0.375 * height;         // from `inside` to the cut
    const Eigen::Vector3d foot = inside - h * m;  // on the cut
    // Where the ray from `inside` along u leaves the half: the mother's surface or the cut, at
    // separation / 2 from the mother's centroid plane.
    auto boundary = [&](const Eigen::Vector3d& u) -> Eigen::Vector3d {
      double reach = ray_hit(surface, inside, u);
      if (m.dot(u) < 0) reach = std::min(reach, h / -m.dot(u));
      if (!std::isfinite(reach)) throw std::runtime_error("divide_shape: a ray from inside left the surface");
      return inside + reach * u;
    };
    Eigen::Matrix3Xd targets(3, daughter.positions.cols());
    for (Eigen::Index a = 0; a < targets.cols(); ++a) {
      const Eigen::Vector3d u = daughter.positions.col(a).normalized();
      targets.col(a) = boundary(u);
      // On the cut, the points go by equal area instead: seen from `inside`, the flat face's
      // area per solid angle grows ~20-fold from its centre to its rim, which would crowd the
      // vertices in the middle and stretch the triangles at the rim. In the direction e of
      // the ray's foot, with the rim at rho_rim seen at the polar angle alpha_rim from -m, the
      // point at polar angle alpha goes to rho = rho_rim sqrt((1 - cos alpha) / (1 -
      // cos alpha_rim)): the share of directions within alpha becomes the share of the face's
      // area within rho (exact for a disc).
      const double cos_alpha = -m.dot(u);
      if (!(cos_alpha > 0) || std::abs(m.dot(targets.col(a) - foot)) > 1e-12 * (1 + h)) continue;
      const Eigen::Vector3d along = u + cos_alpha * m;  // u's component in the cut plane
      if (along.norm() < 1e-12) {
        targets.col(a) = foot;
        continue;
      }
      const Eigen::Vector3d e = along.normalized();
      const double rim = ray_hit(surface, foot, e);
      if (!std::isfinite(rim)) throw std::runtime_error("divide_shape: the cut's rim was not found");
      const double cos_rim = h / std::hypot(h, rim);
      const double share = std::min(1.0, (1 - cos_alpha) / (1 - cos_rim));
      targets.col(a) = foot + rim * std::sqrt(share) * e;
    }
    // Flattened faces of the mother (a contact with a neighbour) are seen at grazing angles
    // too, and no closed formula spreads points there: a few steps of Laplacian smoothing of
    // the points, each projected back onto the half's boundary along its ray from `inside`,
    // even out the triangles. Measured at level 2 (I_e 6 is equilateral): a daughter cut
    // nearly parallel to her mother's contact face 46.5 -> 11.5; a sphere's halves 7.8 -> 10.5
    // (the price: the smoothing knows nothing of the subdivision limit).
    targets = smooth_along_rays(daughter.mesh, std::move(targets), inside, boundary, kSmoothingSweeps);
    // Where the half is far from convex (a mother indented by her neighbours), rays from one
    // point still meet parts of it at grazing angles, and the net has triangles of aspect
    // ratio 5-13: relaxed along its own limit surface (relax_control_net, to 2.5 at most).
    out.daughters[side] = relax_control_net(daughter.mesh, fit_limit_points(daughter.mesh, targets)).control.positions;
  }
  return out;
}

Eigen::Vector3d hertwig_normal(const Tessellation& s, const Eigen::Vector3d& draw) {
  const Eigen::Vector3d c = volume_centroid(s);
  // Tetrahedra (c, a, b, d): integral of x x^T = V / 20 (a a^T + b b^T + d d^T + s s^T), s = a + b + d.
  Eigen::Matrix3d moments = Eigen::Matrix3d::Zero();
  for (const auto& t : s.triangles) {
    const Eigen::Vector3d a = s.vertices[t[0]] - c, b = s.vertices[t[1]] - c, d = s.vertices[t[2]] - c;
    const double v = a.dot(b.cross(d)) / 6;
    const Eigen::Vector3d sum = a + b + d;
    moments += v / 20 * (a * a.transpose() + b * b.transpose() + d * d.transpose() + sum * sum.transpose());
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(moments);  // increasing eigenvalues
  const Eigen::Vector3d l = eigen.eigenvalues();
  if (l(2) > 1.01 * l(1)) return eigen.eigenvectors().col(2);
  if (l(1) > 1.01 * l(0)) {
    const Eigen::Vector3d shortest = eigen.eigenvectors().col(0);
    const Eigen::Vector3d in_plane = draw - draw.dot(shortest) * shortest;
    // A draw along the shortest axis itself (measure zero) falls back to a long axis.
    return in_plane.norm() > 1e-6 ? Eigen::Vector3d(in_plane.normalized()) : Eigen::Vector3d(eigen.eigenvectors().col(2));
  }
  return draw;
}

}  // namespace activesurf
