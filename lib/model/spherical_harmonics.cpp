#include "model/spherical_harmonics.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace activesurf {
namespace {

// P_l^m(x) without the Condon-Shortley phase and its derivative d/dtheta (x = cos theta),
// by the standard upward recurrence in l.
void legendre(int l, int m, double x, double s, double* p, double* dp_dtheta) {
  double pmm = 1.0;
  for (int k = 1; k <= m; ++k) pmm *= (2 * k - 1) * s;
  double p_prev = 0.0, p_cur = pmm;  // P_{m-1}^m = 0, P_m^m
  for (int k = m + 1; k <= l; ++k) {
    const double next = ((2 * k - 1) * x * p_cur - (k + m - 1) * p_prev) / (k - m);
    p_prev = p_cur;
    p_cur = next;
  }
  *p = p_cur;
  // (1 - x^2) dP_l^m/dx = (l + m) P_{l-1}^m - l x P_l^m and d/dtheta = -sin(theta) d/dx.
  if (l == 0) {
    *dp_dtheta = 0.0;
  } else if (s > 0) {
    *dp_dtheta = -((l + m) * p_prev - l * x * p_cur) / s;
  } else {
    *dp_dtheta = 0.0;  // only reached exactly at a pole, where callers take the limit
  }
}

double factorial_ratio(int A, int a) {  // (A - a)! / (A + a)!
  double r = 1.0;
  for (int k = A - a + 1; k <= A + a; ++k) r /= k;
  return r;
}

}  // namespace

HarmonicValue real_spherical_harmonic(int A, int a, const Eigen::Vector3d& direction) {
  if (A < 0 || std::abs(a) > A)
    throw std::invalid_argument("spherical harmonic needs 0 <= |a| <= A, got A = " + std::to_string(A) +
                                ", a = " + std::to_string(a));
  const Eigen::Vector3d d = direction.normalized();
  const double x = std::clamp(d.z(), -1.0, 1.0);
  const double s = std::sqrt(std::max(0.0, 1.0 - x * x));
  const double phi = std::atan2(d.y(), d.x());
  const int m = std::abs(a);
  double p, dp;
  legendre(A, m, x, s, &p, &dp);
  const double norm = std::sqrt((2 * A + 1) / (4 * std::numbers::pi) * factorial_ratio(A, m)) *
                      (m == 0 ? 1.0 : std::sqrt(2.0));
  const double trig = a > 0 ? std::cos(m * phi) : a < 0 ? std::sin(m * phi) : 1.0;
  const double dtrig = a > 0 ? -m * std::sin(m * phi) : a < 0 ? m * std::cos(m * phi) : 0.0;
  HarmonicValue out;
  out.value = norm * p * trig;
  // grad = dY/dtheta e_theta + (1 / sin theta) dY/dphi e_phi; P_A^m / sin(theta) is finite for
  // m >= 1, and the pole itself is never a quadrature point.
  const Eigen::Vector3d e_theta(x * std::cos(phi), x * std::sin(phi), -s);
  const Eigen::Vector3d e_phi(-std::sin(phi), std::cos(phi), 0.0);
  out.surface_gradient = norm * (dp * trig * e_theta + (s > 0 ? p / s : 0.0) * dtrig * e_phi);
  return out;
}

double evaluate_harmonic_series(const std::vector<HarmonicCoefficient>& series, const Eigen::Vector3d& direction) {
  double v = 0;
  for (const auto& c : series) v += c.value * real_spherical_harmonic(c.A, c.a, direction).value;
  return v;
}

double pattern_tension(const std::vector<HarmonicCoefficient>& pattern, double radius, const Eigen::Vector3d& d) {
  return evaluate_harmonic_series(pattern, d) / radius;
}

std::vector<HarmonicCoefficient> uniform_part(const std::vector<HarmonicCoefficient>& pattern) {
  std::vector<HarmonicCoefficient> uniform;
  for (const HarmonicCoefficient& c : pattern)
    if (c.A == 0) uniform.push_back(c);
  return uniform;
}

double uniform_tension(const std::vector<HarmonicCoefficient>& pattern, double radius) {
  return pattern_tension(uniform_part(pattern), radius, Eigen::Vector3d::UnitZ());
}

}  // namespace activesurf
