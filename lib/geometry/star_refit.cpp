#include "geometry/star_refit.hpp"

#include <cmath>

#include "geometry/sphere_fit.hpp"
#include "geometry/tessellation_queries.hpp"

namespace activesurf {
namespace {
constexpr int kSmoothingSweeps = 20;
}  // namespace

Eigen::Matrix3Xd smooth_along_rays(const TriangleMesh& mesh, Eigen::Matrix3Xd points, const Eigen::Vector3d& inside,
                                   const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& boundary, int sweeps) {
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    Eigen::Matrix3Xd smoothed = points;
    for (int a = 0; a < static_cast<int>(points.cols()); ++a) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      const auto ring = mesh.neighbours(a);
      for (const int b : ring) mean += points.col(b);
      mean /= static_cast<double>(ring.size());
      smoothed.col(a) = boundary((0.5 * (points.col(a) + mean) - inside).normalized());
    }
    points = std::move(smoothed);
  }
  return points;
}

std::optional<Remeshed> refit_star_shaped(const TriangleMesh& mesh, const Positions& X, const ControlMesh& sphere) {
  const Tessellation surface = LimitTessellator(mesh).tessellate(X);
  const Eigen::Vector3d inside = volume_centroid(surface);
  if (!star_shaped_from(surface, inside)) return std::nullopt;
  bool missed = false;
  auto boundary = [&](const Eigen::Vector3d& u) -> Eigen::Vector3d {
    // A ray through a vertex or an edge can slip between its triangles at round-off (seen at
    // a spheroid's tip, on its axis): tilted by 1e-7, it hits one of them.
    const Eigen::Vector3d tilt = u.unitOrthogonal();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d v = (u + 1e-7 * k * tilt).normalized();
      if (const double reach = ray_hit(surface, inside, v); std::isfinite(reach)) return inside + reach * v;
    }
    missed = true;
    return inside;
  };
  Eigen::Matrix3Xd targets(3, sphere.positions.cols());
  for (Eigen::Index a = 0; a < targets.cols(); ++a) targets.col(a) = boundary(sphere.positions.col(a).normalized());
  targets = smooth_along_rays(sphere.mesh, std::move(targets), inside, boundary, kSmoothingSweeps);
  if (missed) return std::nullopt;
  Remeshed out{{sphere.mesh, fit_limit_points(sphere.mesh, targets)}, 1, 0, 0};
  const double volume = enclosed_volume(mesh, X);
  out.volume_scale = scale_to_volume(sphere.mesh, out.control.positions, volume);
  return out;
}

}  // namespace activesurf
