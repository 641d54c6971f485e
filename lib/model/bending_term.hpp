#pragma once
#include "model/element_integrator.hpp"
#include "model/invariant_chain.hpp"

namespace activesurf {

// Helfrich bending: E = int kappa/2 (H - C0)^2 dS with H = g^ij C_ij, C_ij = -n . d_i e_j
// (H = 2/R on a sphere with the outward normal). Its first variation is the t_e, m_e pair of
// paper Eq. 3. Invariants: the metric g_ij and b_ij = J C_ij = -d_i e_j . (e_1 x e_2).
class BendingTerm : public InvariantTerm<BendingTerm, TermRole::energy> {
 public:
  BendingTerm(double kappa, double spontaneous_curvature);
  double kappa() const { return kappa_; }

  static constexpr std::array<int, 5> active_slots = {1, 2, 3, 4, 5};  // e_i, d_i e_j
  static constexpr std::array<Invariant, 6> invariants = {dot_of(1, 1),       dot_of(1, 2),       dot_of(2, 2),
                                                          triple_of(3, 1, 2), triple_of(4, 1, 2), triple_of(5, 1, 2)};

  template <typename T>
  T of_invariants(const std::array<T, 6>& u, int, int) const {
    using std::sqrt;
    const T& g11 = u[0];
    const T& g12 = u[1];
    const T& g22 = u[2];
    const T det = g11 * g22 - g12 * g12;  // J^2
    const T J = sqrt(det);
    // H = g^ij C_ij = (g22 C11 - 2 g12 C12 + g11 C22) / det g, with C_ij J = -u_{3..5}.
    const T H = -1.0 * (g22 * u[3] - 2.0 * g12 * u[4] + g11 * u[5]) / (J * det);
    const T d = H - c0_;
    return 0.5 * kappa_ * d * d * J;
  }

 private:
  double kappa_, c0_;
};

}  // namespace activesurf
