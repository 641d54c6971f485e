#pragma once
#include <Eigen/Dense>

#include "geometry/surface_point.hpp"
#include "model/adhesion_potential.hpp"

namespace activesurf {

// Value, gradient and Hessian blocks of the interaction energy between element e of a cell
// I and element f of a cell J (paper Eq. 16 restricted to the pair):
//   F_ef = sum_q sum_p (w_q / 2) (w_p / 2) |e_1 x e_2|_q |e_1 x e_2|_p phi(|x_q - x_p|),
// on the tables' quadrature (the interaction rule, independent of the mechanics rule).
// Gradients are with respect to the element dofs (3 K_e for I, 3 K_f for J, table order).
// Its variation is the phi' force density (Eq. 19) and the phi tension (Eq. 20). The
// derivatives are analytic: phi(r) J_q J_p with J = |e_1 x e_2| (adhesion_term.cpp).
struct PairDerivatives {
  double value = 0;
  Eigen::VectorXd grad_I, grad_J;
  Eigen::MatrixXd H_II, H_IJ, H_JJ;  // H_JI = H_IJ^T
};

class AdhesionTerm {
 public:
  explicit AdhesionTerm(AdhesionPotential potential) : phi_(potential) {}
  const AdhesionPotential& potential() const { return phi_; }

  double pair_value(const BasisTable& tI, int e, const Positions& XI, const BasisTable& tJ, int f,
                    const Positions& XJ) const;
  PairDerivatives pair_derivatives(const BasisTable& tI, int e, const Positions& XI, const BasisTable& tJ, int f,
                                   const Positions& XJ, bool hessian) const;

 private:
  AdhesionPotential phi_;
};

}  // namespace activesurf
