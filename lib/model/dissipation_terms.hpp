#pragma once
#include "model/element_integrator.hpp"
#include "model/invariant_chain.hpp"

namespace activesurf {

// Dissipation potential R(V; X) = int eta v_ij v^ij dS + int xi/2 |v|^2 dS (docs/design.md §1), with
// v = sum V_a B_a and v_ij = (e_i . d_j v + e_j . d_i v) / 2 = (d_t g_ij) / 2. Its derivative
// dR/dV = M(X) V is the viscous (t_d = 2 eta v^ij, paper Eq. 3-4) plus friction (f_d = -xi v,
// Eq. 7) part of the residual. Both terms are one density; eta or xi may be zero. With
// element_derivatives (element_integrator.hpp) the velocity part of the gradient is the
// residual M(X) V, the (V, V) Hessian block is M(X) and the (V, X) block d(M(X) V)/dX.
// Invariants: the metric g_ij, e_i . d_j v (whose symmetric part is v_ij) and |v|^2.
class DissipationTerm : public InvariantTerm<DissipationTerm, TermRole::dissipation> {
 public:
  DissipationTerm(double viscosity, double friction);
  double viscosity() const { return eta_; }
  double friction() const { return xi_; }

  static constexpr std::array<int, 5> active_slots = {1, 2, 6, 7, 8};  // e_i, v, d_i v
  static constexpr std::array<Invariant, 8> invariants = {dot_of(1, 1), dot_of(1, 2), dot_of(2, 2), dot_of(1, 7),
                                                          dot_of(1, 8), dot_of(2, 7), dot_of(2, 8), dot_of(6, 6)};

  template <typename T>
  T of_invariants(const std::array<T, 8>& u, int, int) const {
    using std::sqrt;
    const T& g11 = u[0];
    const T& g12 = u[1];
    const T& g22 = u[2];
    const T J2 = g11 * g22 - g12 * g12;
    const T& r11 = u[3];
    const T& r22 = u[6];
    const T r12 = 0.5 * (u[4] + u[5]);
    // v_ij v^ij = g^ik g^jl v_ij v_kl with g^-1 = adj(g) / det g, det g = J^2.
    const T a12 = -1.0 * g12;  // adjugate (g22, -g12; -g12, g11)
    const T p11 = g22 * r11 + a12 * r12, p12 = g22 * r12 + a12 * r22;  // adj * r
    const T p21 = a12 * r11 + g11 * r12, p22 = a12 * r12 + g11 * r22;
    const T contraction = (p11 * p11 + 2.0 * p12 * p21 + p22 * p22) / (J2 * J2);
    return (eta_ * contraction + 0.5 * xi_ * u[7]) * sqrt(J2);
  }

 private:
  double eta_, xi_;
};

}  // namespace activesurf
