#include "studies/sphere_flow_solution.hpp"

#include <cmath>
#include <numbers>

namespace activesurf {

SphereFlowSolution::SphereFlowSolution(SphereFlowParameters p) : p_(std::move(p)) {
  const double l = p_.radius, eta = p_.eta;
  const double xt = p_.xi * l * l / eta;  // xi l^2 / eta
  const double s = 2.0 + xt / 2.0;
  for (const auto& g : p_.tension) {
    const double L = g.A * (g.A + 1.0);
    double phi = 0;
    if (g.A > 0) phi = g.value * p_.xi * std::pow(l, 4) / (4 * eta * eta) / (L * (1 + xt / 2) + s * (xt / 2 - 1));
    double bracket = L * phi - l * l / eta * g.value;
    phi_.push_back({g.A, g.a, phi});
    vn_.push_back({g.A, g.a, bracket / (s * l)});
  }
  // The uniform part of the normal stress: pressure and the bending pressure of a sphere.
  const double uniform = std::sqrt(4 * std::numbers::pi) * std::pow(l, 3) / (2 * eta) *
                         (p_.pressure * l + p_.kappa * (2 / l - p_.c0) * p_.c0);
  vn_.push_back({0, 0, uniform / (s * l)});
}

Eigen::Vector3d SphereFlowSolution::velocity(const Eigen::Vector3d& d) const {
  const double l = p_.radius;
  const Eigen::Vector3d n = d.normalized();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  // v = grad_S phi + v_n n; on the sphere of radius l, grad_S (Y / l) = grad_unit Y / l^2.
  for (const auto& c : phi_)
    if (c.value != 0) v += c.value / (l * l) * real_spherical_harmonic(c.A, c.a, n).surface_gradient;
  for (const auto& c : vn_) v += c.value / l * real_spherical_harmonic(c.A, c.a, n).value * n;
  return v;
}

}  // namespace activesurf
