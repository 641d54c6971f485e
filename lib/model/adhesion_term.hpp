#pragma once
#include <Eigen/Dense>
#include <vector>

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
// One interaction quadrature point of an element: x, the surface Jacobian J = |e_1 x e_2|
// with its derivatives in (e_1, e_2) (second ones only when asked for), and w_q / 2.
struct InteractionPoint {
  Eigen::Vector3d x;
  double J = 0, w = 0;
  Eigen::Matrix<double, 6, 1> dJ;
  Eigen::Matrix<double, 6, 6> d2J;
};
using InteractionPoints = std::vector<InteractionPoint>;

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

  // The same from the elements' points, evaluated once per element when an element takes
  // part in many pairs (second: with the second derivatives of J, needed for Hessians).
  InteractionPoints element_points(const BasisTable& t, int e, const Positions& X, bool second) const;
  double pair_value(const InteractionPoints& A, const InteractionPoints& B) const;
  PairDerivatives pair_derivatives(const BasisTable& tI, int e, const InteractionPoints& A, const BasisTable& tJ,
                                   int f, const InteractionPoints& B, bool hessian) const;

 private:
  AdhesionPotential phi_;
};

}  // namespace activesurf
