#include "studies/sphere_convergence.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/sphere_fit.hpp"
#include "geometry/surface_integrals.hpp"
#include "mesh/icosphere.hpp"

namespace activesurf {

FittedSphereErrors fitted_sphere_errors(int level, double radius, const QuadratureRule& rule) {
  const ControlMesh ico = make_icosphere(level);
  const Eigen::Matrix3Xd X = fit_sphere(ico.mesh, ico.positions, radius);
  const BasisTable table(ico.mesh, rule);

  FittedSphereErrors r;
  r.level = level;
  r.num_vertices = ico.mesh.num_vertices();
  for (const auto& e : ico.mesh.edges()) r.h += (X.col(e.v0) - X.col(e.v1)).norm();
  r.h /= static_cast<double>(ico.mesh.edges().size());

  const double H0 = 2.0 / radius;
  double area = 0, volume = 0, total_h = 0, h_err2 = 0;
  for_each_surface_point(table, X, [&](int, int, const SurfacePoint& p, double dS) {
    area += dS;
    volume += p.x.dot(p.n) * dS / 3.0;
    total_h += p.H * dS;
    h_err2 += (p.H - H0) * (p.H - H0) * dS;
    r.curvature_max_error = std::max(r.curvature_max_error, std::abs(p.H - H0) / H0);
  });
  const double area0 = 4 * std::numbers::pi * radius * radius;
  const double volume0 = area0 * radius / 3;
  r.area_error = std::abs(area - area0) / area0;
  r.volume_error = std::abs(volume - volume0) / volume0;
  r.total_curvature_error = std::abs(total_h - H0 * area0) / (H0 * area0);
  r.curvature_l2_error = std::sqrt(h_err2 / (H0 * H0 * area0));
  return r;
}

std::vector<double> observed_orders(const std::vector<double>& h, const std::vector<double>& error) {
  std::vector<double> orders;
  for (std::size_t k = 0; k + 1 < h.size() && k + 1 < error.size(); ++k)
    orders.push_back(std::log(error[k] / error[k + 1]) / std::log(h[k] / h[k + 1]));
  return orders;
}

}  // namespace activesurf
