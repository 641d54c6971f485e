#pragma once
#include <vector>

#include "assembly/cell_model.hpp"
#include "assembly/cell_pattern.hpp"

namespace activesurf {

// One evaluation of one cell. The rate form is the IDA residual (docs/design.md §2),
//   F_X = dR/dXdot + dE/dX - P dV/dX,          F_P = dV/dX . Xdot - V0'(t) + (V - V0(t)) / tau_V,
// the step form the semi-implicit Euler step (paper Eqs. 12-15), in the new positions,
//   G_X = dPhi/dX + dE/dX - P dV/dX,           G_P = V - V0(t),
// with the same energy terms E in both; only the dissipation (R(Xdot; X) or the incremental
// Phi(X)) and the constraint row differ. The matrix written is
//   alpha dF/dX + beta dF/dXdot + dF/dP      (IDA: alpha = 1, beta = c_j; step form: alpha = 1).
struct CellRequest {
  double t = 0;
  const double* y = nullptr;             // the cell's unknowns (positions, then its pressure)
  const double* ydot = nullptr;          // rate form: their time derivatives
  const PointTerm* dissipation = nullptr;  // DissipationTerm (rate form) or IncrementalDissipation
  bool step_form = false;
  double* F = nullptr;                   // the cell's residual rows, overwritten (or null)
  double* block = nullptr;               // the cell's block values (CellPattern order), added to (or null)
  double alpha = 1, beta = 0;
};

// The energy terms of a cell: the one list every integrator assembles. A term of the library
// is added here and nowhere else; a program's own terms come in through CellModel::extra_terms.
std::vector<const PointTerm*> energy_terms(const CellModel& model);

// A cell's residual and Jacobian block: one pass over its elements in which every term adds
// into one PointSums per quadrature point (point_sums.hpp), spread once onto the element
// dofs by the basis (fixed-size kernels for the 11 and 12 controls of icosphere patches) and
// written into the block through the CellPattern's precomputed positions.
class CellOperator {
 public:
  CellOperator(const CellModel& model, const CellPattern& pattern);

  void evaluate(const CellRequest& request) const;
  // Sum of the energy terms (tension, bending, ...) at positions X (the cell's first 3n unknowns).
  double energy(const double* y) const;

 private:
  template <int KC>
  void element(int e, const CellRequest& r, double P, double* pressure_row, double* pressure_column,
               double& volume, double& volume_rate) const;

  const CellModel& model_;
  const CellPattern& pattern_;
  std::vector<const PointTerm*> terms_;
};

}  // namespace activesurf
