#include "geometry/net_relaxation.hpp"

#include "geometry/dense_limit_surface.hpp"
#include "geometry/limit_positions.hpp"
#include "geometry/sphere_fit.hpp"
#include "geometry/surface_integrals.hpp"
#include "subdivision/quadrature.hpp"

namespace activesurf {
namespace {

constexpr int kSweepsPerRound = 5;

// One sweep: every point half-way to its ring's mean along the surface, then back onto it.
Eigen::Matrix3Xd slide(const TriangleMesh& mesh, const Eigen::Matrix3Xd& P, const DenseLimitSurface& surface) {
  Eigen::Matrix3Xd moved(3, P.cols());
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const auto ring = mesh.neighbours(v);  // in order around v
    Eigen::Vector3d mean = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const Eigen::Vector3d a = P.col(ring[k]) - P.col(v), b = P.col(ring[(k + 1) % ring.size()]) - P.col(v);
      mean += a;
      normal += a.cross(b);
    }
    mean /= static_cast<double>(ring.size());
    normal.normalize();
    // Only the tangential part: the normal part is the surface's curvature, which a plain
    // Laplacian step would flatten and the projection undo, drifting the points towards the
    // most curved parts.
    moved.col(v) = surface.closest_point(P.col(v) + 0.5 * (mean - normal.dot(mean) * normal));
  }
  return moved;
}

}  // namespace

Remeshed relax_control_net(const TriangleMesh& mesh, const Positions& X, double good_enough, int max_sweeps) {
  Remeshed out{{mesh, X}, 1, 0, 0};
  if (worst_aspect_ratio(mesh, X) <= good_enough) return out;
  using Measure = DenseLimitSurface::EdgeMeasure;
  const DenseLimitSurface surface(mesh, X, DenseLimitSurface::edge_of(mesh, X, Measure::mean) / 6, Measure::mean);
  out.subdivisions = surface.subdivisions();
  Eigen::Matrix3Xd P = limit_positions(mesh, X);
  for (int sweep = 1; sweep <= max_sweeps; ++sweep) {
    P = slide(mesh, P, surface);
    out.sweeps = sweep;
    if (sweep % kSweepsPerRound != 0 && sweep != max_sweeps) continue;
    out.control.positions = fit_limit_points(mesh, P);
    if (worst_aspect_ratio(mesh, out.control.positions) <= good_enough) break;
  }
  const double volume = measure_surface(BasisTable(mesh, triangle_rule(6)), X).volume;
  out.volume_scale = scale_to_volume(mesh, out.control.positions, volume);
  return out;
}

}  // namespace activesurf
