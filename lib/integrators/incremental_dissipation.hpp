#pragma once
#include <vector>

#include "model/element_integrator.hpp"

namespace activesurf {

// The dissipation of one semi-implicit Euler step (paper Eqs. 12-13) as an incremental
// potential in the new positions X = X^{n+1}:
//   Phi(X) = dt * int_n [ eta v_ij v^ij + xi/2 |v|^2 ] dS_n,
//   v_ij = (g_ij(X) - g^n_ij) / (2 dt),  v = (x(X) - x^n) / dt,
// with indices raised by g^n and the area element of step n. Its gradient gives the
// paper's viscous tension eta (g^{n+1} - g^n)/dt and the friction force, evaluated with the
// geometry of step n; Phi + E is minimised at each step under the volume constraint, which
// makes the scheme variational (dissipative for constant tension).
class IncrementalDissipation {
 public:
  IncrementalDissipation(double viscosity, double friction) : eta_(viscosity), xi_(friction) {}

  // Stores the step-n geometry at every quadrature point.
  void set_previous_state(const BasisTable& table, const Positions& X_n, double dt);

  static constexpr std::array<int, 3> active_slots = {0, 1, 2};  // x, e_1, e_2

  template <typename T>
  T density(const PointVariables<T>& z, int e, int q) const {
    const Point& p = points_[static_cast<std::size_t>(e) * points_per_element_ + q];
    const T d11 = 0.5 * (dot(z.e1(), z.e1()) - p.g11) / dt_;
    const T d22 = 0.5 * (dot(z.e2(), z.e2()) - p.g22) / dt_;
    const T d12 = 0.5 * (dot(z.e1(), z.e2()) - p.g12) / dt_;
    // v_ij v^ij with g^-1 of step n: tr(G^-1 D G^-1 D).
    const T a11 = p.i11 * d11 + p.i12 * d12, a12 = p.i11 * d12 + p.i12 * d22;
    const T a21 = p.i12 * d11 + p.i22 * d12, a22 = p.i12 * d12 + p.i22 * d22;
    const T viscous = a11 * a11 + 2.0 * a12 * a21 + a22 * a22;
    const Vec3<T> dx = {(z.x()[0] - p.x[0]) / dt_, (z.x()[1] - p.x[1]) / dt_, (z.x()[2] - p.x[2]) / dt_};
    return dt_ * p.J * (eta_ * viscous + 0.5 * xi_ * dot(dx, dx));
  }

 private:
  struct Point {
    double x[3], g11, g12, g22, i11, i12, i22, J;
  };
  double eta_, xi_, dt_ = 1;
  int points_per_element_ = 0;
  std::vector<Point> points_;
};

}  // namespace activesurf
