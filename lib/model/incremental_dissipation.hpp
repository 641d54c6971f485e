#pragma once
#include <vector>

#include "model/element_integrator.hpp"
#include "model/invariant_chain.hpp"
#include "model/point_term.hpp"

namespace activesurf {

// The dissipation of one semi-implicit Euler step (paper Eqs. 12-13) as an incremental
// potential in the new positions X = X^{n+1}:
//   Phi(X) = dt * int_n [ eta v_ij v^ij + xi/2 |v|^2 ] dS_n,
//   v_ij = (g_ij(X) - g^n_ij) / (2 dt),  v = (x(X) - x^n) / dt,
// with indices raised by g^n and the area element of step n. Its gradient gives the
// paper's viscous tension eta (g^{n+1} - g^n)/dt and the friction force, evaluated with the
// geometry of step n; Phi + E is minimised at each step under the volume constraint, which
// makes the scheme variational (dissipative for constant tension). As a term it is an
// energy in X (TermRole::energy): the viscous part through the metric invariants, the
// friction part (quadratic in x) directly.
class IncrementalDissipation : public PointTerm {
 public:
  IncrementalDissipation(double viscosity, double friction) : eta_(viscosity), xi_(friction) {}

  // Stores the step-n geometry at every quadrature point.
  void set_previous_state(const BasisTable& table, const Positions& X_n, double dt);

  static constexpr std::array<int, 3> active_slots = {0, 1, 2};  // x, e_1, e_2

  template <typename T>
  T density(const PointVariables<T>& z, int e, int q) const {
    const Point& p = point(e, q);
    Vec3<T> dx;
    for (int k = 0; k < 3; ++k) dx[k] = z.x()[k] - p.x[k];
    return Viscous{this}.of_invariants(invariants_of(z, Viscous::invariants), e, q) + (0.5 * xi_ * p.J / dt_) * dot(dx, dx);
  }

  void add_point(const PointVariables<double>& z, int e, int q, double w, PointSums& out) const override;
  double point_value(const PointVariables<double>& z, int e, int q) const override { return density(z, e, q); }

 private:
  struct Point {
    double x[3], g11, g12, g22, i11, i12, i22, J;
  };
  const Point& point(int e, int q) const { return points_[static_cast<std::size_t>(e) * points_per_element_ + q]; }

  // dt J_n eta tr(G_n^-1 D G_n^-1 D), D = (g - g_n) / (2 dt), in the invariants g_ij (a view
  // made where it is used, so copies of the term never point at another one's data).
  struct Viscous {
    const IncrementalDissipation* owner;
    static constexpr std::array<int, 2> active_slots = {1, 2};
    static constexpr std::array<Invariant, 3> invariants = {dot_of(1, 1), dot_of(1, 2), dot_of(2, 2)};
    template <typename T>
    T of_invariants(const std::array<T, 3>& g, int e, int q) const {
      const Point& p = owner->point(e, q);
      const double dt = owner->dt_;
      const T d11 = 0.5 * (g[0] - p.g11) / dt, d12 = 0.5 * (g[1] - p.g12) / dt, d22 = 0.5 * (g[2] - p.g22) / dt;
      // v_ij v^ij with g^-1 of step n: tr(G^-1 D G^-1 D).
      const T a11 = p.i11 * d11 + p.i12 * d12, a12 = p.i11 * d12 + p.i12 * d22;
      const T a21 = p.i12 * d11 + p.i22 * d12, a22 = p.i12 * d12 + p.i22 * d22;
      return (dt * p.J * owner->eta_) * (a11 * a11 + 2.0 * a12 * a21 + a22 * a22);
    }
  };

  double eta_, xi_, dt_ = 1;
  int points_per_element_ = 0;
  std::vector<Point> points_;
};

}  // namespace activesurf
