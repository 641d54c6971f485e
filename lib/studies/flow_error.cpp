#include "studies/flow_error.hpp"

#include <cmath>

#include <vector>

#include "geometry/surface_integrals.hpp"
#include "model/spherical_harmonics.hpp"
#include "subdivision/box_spline.hpp"

namespace activesurf {
namespace {

Eigen::Vector3d velocity_at(const BasisTable& table, const Positions& Xdot, int e, int q) {
  const auto shape = table.shape_matrix(e, q);
  const auto controls = table.controls(e);
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (std::size_t a = 0; a < controls.size(); ++a) v += shape(kValue, static_cast<Eigen::Index>(a)) * Xdot.col(controls[a]);
  return v;
}

}  // namespace

double relative_l2_velocity_error(const BasisTable& table, const Positions& X, const Positions& Xdot,
                                  const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& reference) {
  double err2 = 0, ref2 = 0;
  for_each_surface_point(table, X, [&](int e, int q, const SurfacePoint& p, double dS) {
    const Eigen::Vector3d v = velocity_at(table, Xdot, e, q), vr = reference(p.x);
    err2 += (v - vr).squaredNorm() * dS;
    ref2 += vr.squaredNorm() * dS;
  });
  return std::sqrt(err2 / ref2);
}

double relative_low_mode_velocity_error(const BasisTable& table, const Positions& X, const Positions& Xdot,
                                        const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& reference,
                                        int max_degree) {
  const int modes = (max_degree + 1) * (max_degree + 1);
  std::vector<Eigen::Vector3d> coefficients(modes, Eigen::Vector3d::Zero());  // normal, gradient, curl
  double ref2 = 0;
  for_each_surface_point(table, X, [&](int e, int q, const SurfacePoint& p, double dS) {
    const Eigen::Vector3d vr = reference(p.x), error = velocity_at(table, Xdot, e, q) - vr;
    const Eigen::Vector3d r = p.x.normalized();
    ref2 += vr.squaredNorm() * dS;
    for (int A = 0, m = 0; A <= max_degree; ++A)
      for (int a = -A; a <= A; ++a, ++m) {
        const HarmonicValue Y = real_spherical_harmonic(A, a, r);
        coefficients[m] += dS * Eigen::Vector3d(error.dot(r) * Y.value, error.dot(Y.surface_gradient),
                                                error.dot(r.cross(Y.surface_gradient)));
      }
  });
  double low2 = 0;
  for (int A = 0, m = 0; A <= max_degree; ++A)
    for (int a = -A; a <= A; ++a, ++m) {
      const Eigen::Vector3d& c = coefficients[m];
      low2 += c[0] * c[0] + (A > 0 ? (c[1] * c[1] + c[2] * c[2]) / (A * (A + 1.0)) : 0.0);
    }
  return std::sqrt(low2 / ref2);
}

}  // namespace activesurf
