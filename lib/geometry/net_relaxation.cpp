#include "geometry/net_relaxation.hpp"

#include "geometry/dense_limit_surface.hpp"
#include "geometry/limit_positions.hpp"
#include "geometry/sphere_fit.hpp"

namespace activesurf {
namespace {

using Measure = DenseLimitSurface::EdgeMeasure;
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
  Remeshed best{{mesh, X}, 1, 0, 0};
  double best_aspect = worst_aspect_ratio(mesh, X);
  if (best_aspect <= good_enough) return best;
  const DenseLimitSurface surface(mesh, X, DenseLimitSurface::edge_of(mesh, X, Measure::mean) / 6, Measure::mean);
  Eigen::Matrix3Xd P = limit_positions(mesh, X);
  // The best net of the rounds, or the old one: on a wedge's sharp edge the points crowd again
  // after a few rounds (seen 1.87 -> 2.05 after 5 sweeps -> 31 after 20).
  for (int sweep = 1; sweep <= max_sweeps && best_aspect > good_enough; ++sweep) {
    P = slide(mesh, P, surface);
    if (sweep % kSweepsPerRound != 0 && sweep != max_sweeps) continue;
    Eigen::Matrix3Xd Y = fit_limit_points(mesh, P);
    if (const double aspect = worst_aspect_ratio(mesh, Y); aspect < best_aspect) {
      best = {{mesh, std::move(Y)}, 1, 0, surface.subdivisions(), sweep};
      best_aspect = aspect;
    }
  }
  if (best.sweeps > 0) {
    const double volume = enclosed_volume(mesh, X);
    best.volume_scale = scale_to_volume(mesh, best.control.positions, volume);
  }
  return best;
}

}  // namespace activesurf
