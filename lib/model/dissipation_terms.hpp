#pragma once
#include "model/element_integrator.hpp"

namespace activesurf {

// Dissipation potential R(V; X) = int eta v_ij v^ij dS + int xi/2 |v|^2 dS (DESIGN.md §1), with
// v = sum V_a B_a and v_ij = (e_i . d_j v + e_j . d_i v) / 2 = (d_t g_ij) / 2. Its derivative
// dR/dV = M(X) V is the viscous (t_d = 2 eta v^ij, paper Eq. 3-4) plus friction (f_d = -xi v,
// Eq. 7) part of the residual. Both terms are one density; eta or xi may be zero. With
// element_derivatives (element_integrator.hpp) the velocity part of the gradient is the
// residual M(X) V, the (V, V) Hessian block is M(X) and the (V, X) block d(M(X) V)/dX.
class DissipationTerm {
 public:
  DissipationTerm(double viscosity, double friction);
  double viscosity() const { return eta_; }
  double friction() const { return xi_; }

  static constexpr std::array<int, 5> active_slots = {1, 2, 6, 7, 8};  // e_i, v, d_i v

  template <typename T>
  T density(const PointVariables<T>& z, int, int) const {
    using std::sqrt;
    const Vec3<T> m = cross(z.e1(), z.e2());
    const T J2 = dot(m, m);
    const T g11 = dot(z.e1(), z.e1()), g12 = dot(z.e1(), z.e2()), g22 = dot(z.e2(), z.e2());
    const T r11 = dot(z.e1(), z.v1());
    const T r22 = dot(z.e2(), z.v2());
    const T r12 = 0.5 * (dot(z.e1(), z.v2()) + dot(z.e2(), z.v1()));
    // v_ij v^ij = g^ik g^jl v_ij v_kl with g^-1 = adj(g) / det g, det g = J^2.
    const T a11 = g22, a12 = -1.0 * g12, a22 = g11;  // adjugate
    const T p11 = a11 * r11 + a12 * r12, p12 = a11 * r12 + a12 * r22;  // adj * r
    const T p21 = a12 * r11 + a22 * r12, p22 = a12 * r12 + a22 * r22;
    const T contraction = (p11 * p11 + 2.0 * p12 * p21 + p22 * p22) / (J2 * J2);
    const T J = sqrt(J2);
    return (eta_ * contraction + 0.5 * xi_ * dot(z.v(), z.v())) * J;
  }

 private:
  double eta_, xi_;
};

}  // namespace activesurf
