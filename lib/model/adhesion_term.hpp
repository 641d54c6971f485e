#pragma once
#include <Eigen/Dense>
#include <vector>

#include "geometry/surface_point.hpp"
#include "model/adhesion_potential.hpp"

namespace activesurf {

// The interaction energy between element e of a cell I and element f of a cell J (paper
// Eq. 16 restricted to the pair), on the interaction quadrature (its own rule, independent of
// the mechanics rule):
//   W_ef = sum_q sum_p w_q w_p J_q J_p phi(|x_q - x_p|),   J = |e_1 x e_2|,  w = rule weight / 2.
// Its variation is the phi' force density (Eq. 19) and the phi tension (Eq. 20).
//
// Derivatives are analytic and structured. With N_q the shape row of x at point q (K values)
// and beta_q = dJ_q/dX (3K), the gradient and Hessian need, per point, only partner sums
//   A_q = sum_p w w J_p phi,   m_q = sum_p w w J_p phi' u,   K_q = sum_p w w J_q J_p (phi'' u u^T + phi'/r (I - u u^T))
// (u = (x_q - x_p) / r), spread once per point (element_gradient, element_hessian); only the
// cell-cell block needs the point pairs themselves, as products of nq x np matrices with the
// stacked N and beta (add_pair). Dof vectors and blocks are component-blocked: index k K + a
// for component k of control a (controls in table order).
struct InteractionPoint {
  Eigen::Vector3d x;
  double J = 0, w = 0;
  Eigen::Matrix<double, 6, 1> dJ;   // in (e_1, e_2)
  Eigen::Matrix<double, 6, 6> d2J;  // only when prepared with second derivatives
};

struct InteractionElement {
  int num_controls = 0;
  std::vector<InteractionPoint> points;
  // The points' positions again, contiguous (the distance tests run over them), and the ball
  // around them: point pairs are only visited where the balls come within the cut-off.
  Eigen::Matrix<double, Eigen::Dynamic, 3> x;  // points x 3
  Eigen::Vector3d centre;
  double radius = 0;
  Eigen::MatrixXd N;  // points x K: B_a(x_q)
  Eigen::MatrixXd B;  // points x 3K: dJ_q / dX_(a, k) at column k K + a
  // Partner sums (above), accumulated by add_pair.
  Eigen::VectorXd A;
  Eigen::Matrix3Xd m;
  std::vector<Eigen::Matrix3d> K;  // empty unless prepared with second derivatives
};

// Scratch matrices of add_pair, reused between calls (no allocation per pair).
struct PairWorkspace {
  Eigen::MatrixXd Phi, Psi[3], Omega[3], Khat[6], T, U;
  Eigen::ArrayXd r2, r, phi, dphi, d2phi;  // one point against all partner points
  std::vector<int> near;                   // the partner points within the cut-off
};

// The pair energy's derivatives in the element dofs, in table order (index 3 a + k): the
// reference form that the finite-difference tests check.
struct PairDerivatives {
  double value = 0;
  Eigen::VectorXd grad_I, grad_J;
  Eigen::MatrixXd H_II, H_IJ, H_JJ;  // H_JI = H_IJ^T
};

class AdhesionTerm {
 public:
  explicit AdhesionTerm(AdhesionPotential potential) : phi_(potential) {}
  const AdhesionPotential& potential() const { return phi_; }

  // Interaction points and their dof-space pieces of element e at positions X, partner sums
  // cleared (second: with d2J, needed for Hessians).
  void prepare(const BasisTable& t, int e, const Positions& X, bool second, InteractionElement& out) const;
  // Clears the partner sums only (the geometry is reused for another pass at the same state).
  static void clear_sums(InteractionElement& E, bool second);
  // Adds the pair (I, J) to both elements' partner sums (K only when both were prepared with
  // second derivatives) and returns its energy. With H_IJ, also writes the cell-cell block
  // d2W / dX_I dX_J (3 K_I x 3 K_J, component-blocked), or leaves it empty (size 0) when no
  // point pair lies within the cut-off.
  double add_pair(InteractionElement& I, InteractionElement& J, PairWorkspace& ws, Eigen::MatrixXd* H_IJ) const;
  // The energy of a pair (no sums, no derivatives).
  double pair_energy(const InteractionElement& I, const InteractionElement& J, PairWorkspace& ws) const;
  // Gradient (3K) and Hessian (3K x 3K, added to) of all pairs an element took part in, from
  // its partner sums.
  void element_gradient(const InteractionElement& E, Eigen::Ref<Eigen::VectorXd> g) const;
  void element_hessian(const BasisTable& t, int e, const InteractionElement& E, Eigen::Ref<Eigen::MatrixXd> H) const;

  // One element pair on its own, in table order.
  double pair_value(const BasisTable& tI, int e, const Positions& XI, const BasisTable& tJ, int f,
                    const Positions& XJ) const;
  PairDerivatives pair_derivatives(const BasisTable& tI, int e, const Positions& XI, const BasisTable& tJ, int f,
                                   const Positions& XJ, bool hessian) const;

 private:
  // The partner points of point q of I within the cut-off, with phi and its derivatives
  // there (in ws: near, r, phi, dphi, d2phi); returns how many.
  int near_points(const InteractionElement& I, int q, const InteractionElement& J, PairWorkspace& ws) const;

  AdhesionPotential phi_;
};

}  // namespace activesurf
