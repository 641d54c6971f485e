#pragma once
#include "model/element_integrator.hpp"

namespace activesurf {

// Helfrich bending: E = int kappa/2 (H - C0)^2 dS with H = g^ij C_ij, C_ij = -n . d_i e_j
// (H = 2/R on a sphere with the outward normal). Its first variation is the t_e, m_e pair of
// paper Eq. 3.
class BendingTerm {
 public:
  BendingTerm(double kappa, double spontaneous_curvature);

  static constexpr std::array<int, 5> active_slots = {1, 2, 3, 4, 5};  // e_i, d_i e_j

  template <typename T>
  T density(const PointVariables<T>& z, int, int) const {
    using std::sqrt;
    const Vec3<T> m = cross(z.e1(), z.e2());
    const T J = sqrt(dot(m, m));
    const T g11 = dot(z.e1(), z.e1()), g12 = dot(z.e1(), z.e2()), g22 = dot(z.e2(), z.e2());
    // C_ij J = -m . e_ij; H = g^ij C_ij = (g22 C11 - 2 g12 C12 + g11 C22) / det g, det g = J^2.
    const T c11 = -dot(m, z.e11()), c12 = -dot(m, z.e12()), c22 = -dot(m, z.e22());
    const T H = (g22 * c11 - 2.0 * g12 * c12 + g11 * c22) / (J * J * J);
    const T d = H - c0_;
    return 0.5 * kappa_ * d * d * J;
  }


 private:
  double kappa_, c0_;
};

// Enclosed volume V = (1/3) int X . n dS = (1/3) int X . (e_1 x e_2) ds: the constraint
// V(X) = V0 whose multiplier is the pressure (f_e = P n, paper Eq. 6).
class VolumeTerm {
 public:
  static constexpr std::array<int, 3> active_slots = {0, 1, 2};  // x, e_i

  template <typename T>
  T density(const PointVariables<T>& z, int, int) const {
    return dot(z.x(), cross(z.e1(), z.e2())) / 3.0;
  }

};

}  // namespace activesurf
