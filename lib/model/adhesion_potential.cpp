#include "model/adhesion_potential.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace activesurf {

AdhesionPotential::AdhesionPotential(double depth, double width, double r_min) : D_(depth), l_(width), r_min_(r_min) {
  if (!(depth >= 0)) throw std::invalid_argument("adhesion depth D must be >= 0");
  if (!(width > 0)) throw std::invalid_argument("adhesion width l must be positive");
  if (!(r_min > 0)) throw std::invalid_argument("adhesion r_min must be positive");
}

AdhesionPotential AdhesionPotential::repulsive_part() const {
  AdhesionPotential p = *this;
  p.repulsive_only_ = true;
  return p;
}

AdhesionPotential::Value AdhesionPotential::operator()(double r) const {
  const double rc = cutoff();
  if (r >= rc) return {0, 0, 0};
  // Morse part m(r) = D[(1 - E)^2 - 1], E = exp((r_min - r)/l): m' = 2 D (1 - E) E / l,
  // m'' = 2 D E (2 E - 1) / l^2.
  const double E = std::exp((r_min_ - r) / l_);
  const double m = D_ * ((1 - E) * (1 - E) - 1);
  const double m1 = 2 * D_ * (1 - E) * E / l_;
  const double m2 = 2 * D_ * E * (2 * E - 1) / (l_ * l_);
  if (repulsive_only_) return {m + D_, m1, m2};  // D (1 - E)^2, below r_min only
  if (r <= r_min_) return {m, m1, m2};
  // Smooth step w(s) = s^3 (6 s^2 - 15 s + 10) of s = (r_c - r) / (3 l) (Eq. 27).
  const double L = rc - r_min_, s = (rc - r) / L;
  const double w = s * s * s * (6 * s * s - 15 * s + 10);
  const double ws = 30 * s * s * (s - 1) * (s - 1);  // dw/ds
  const double wss = 60 * s * (s - 1) * (2 * s - 1);  // d2w/ds2
  const double w1 = -ws / L, w2 = wss / (L * L);
  return {m * w, m1 * w + m * w1, m2 * w + 2 * m1 * w1 + m * w2};
}

void AdhesionPotential::evaluate(const double* r_in, int n, double* phi, double* dphi, double* d2phi) const {
  // Chunks of fixed size on the stack (no temporaries on the heap), the rest one by one.
  constexpr int W = chunk;
  using Array = Eigen::Array<double, W, 1>;
  const double L = cutoff() - r_min_;
  int i = 0;
  for (; i + W <= n; i += W) {
    const Eigen::Map<const Array> r(r_in + i);
    const Array E = ((r_min_ - r) / l_).exp();
    const Array m = D_ * ((1 - E).square() - 1);
    const Array m1 = (2 * D_ / l_) * (1 - E) * E;
    const Array m2 = (2 * D_ / (l_ * l_)) * E * (2 * E - 1);
    if (repulsive_only_) {
      const Array inside = (r < r_min_).cast<double>();
      Eigen::Map<Array>(phi + i) = inside * (m + D_);
      Eigen::Map<Array>(dphi + i) = inside * m1;
      Eigen::Map<Array>(d2phi + i) = inside * m2;
      continue;
    }
    const Array s = ((cutoff() - r) / L).max(0.0).min(1.0);  // the step is 1 below r_min
    const Array w = s.cube() * (6 * s.square() - 15 * s + 10);
    const Array w1 = -30 / L * s.square() * (s - 1).square();
    const Array w2 = 60 / (L * L) * s * (s - 1) * (2 * s - 1);
    Eigen::Map<Array>(phi + i) = m * w;
    Eigen::Map<Array>(dphi + i) = m1 * w + m * w1;
    Eigen::Map<Array>(d2phi + i) = m2 * w + 2 * m1 * w1 + m * w2;
  }
  for (; i < n; ++i) {
    const Value v = (*this)(r_in[i]);
    phi[i] = v.phi;
    dphi[i] = v.dphi;
    d2phi[i] = v.d2phi;
  }
}

double AdhesionPotential::zeta(double d) const {
  // Composite Gauss-Legendre (5 points) on [d, r_cut]; the integrand is smooth (C2).
  const double a = d, b = cutoff();
  if (a >= b) return 0;
  static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                              0.2369268850561891};
  const int panels = 400;
  const double h = (b - a) / panels;
  double sum = 0;
  for (int k = 0; k < panels; ++k)
    for (int i = 0; i < 5; ++i) {
      const double rho = a + h * (k + 0.5 + 0.5 * x[i]);
      sum += w[i] * 0.5 * h * rho * (*this)(rho).phi;
    }
  return sum;
}

double AdhesionPotential::equilibrium_separation() const { return r_min_ - l_ * std::log(2.0); }

// Two flat parallel surfaces at distance d interact with energy 2 pi zeta(d) per unit area,
// which adds to the two cortical tensions of the contact: 2 gamma^l = 2 gamma_bar +
// 2 pi zeta(d*), i.e. beta D~ gamma_bar = -2 pi zeta(d*) with D~ = D r_min l / gamma_bar.
double AdhesionPotential::beta() const {
  return -2 * 3.14159265358979323846 * zeta(equilibrium_separation()) / (D_ * r_min_ * l_);
}

}  // namespace activesurf
