#pragma once
#include <vector>

#include "assembly/cell_model.hpp"
#include "assembly/sparse_pattern.hpp"
#include "geometry/contact_search.hpp"
#include "model/adhesion_term.hpp"

#include <optional>

namespace activesurf {

// The discrete virtual-work equations of all cells as the residual of a DAE (DESIGN.md §2):
//   F_X = M(X) Xdot + grad E(X) - P grad V(X)                        (3 rows per vertex)
//   F_P = grad V(X) . Xdot - V0'(t) + (V(X) - V0(t)) / tau_V        (one row per constrained cell)
// Unknowns y per cell, contiguous: control positions (x, y, z of vertex 0, 1, ...), then the
// pressure when it is constrained. An imposed pressure enters F_X as a constant.
// Cell-cell adhesion (paper Eq. 16): the pair term, each cell's interaction basis table (its
// own quadrature rule, independent of the mechanics rule) and the skin margin of the contact
// list: element pairs within cut-off + skin are kept, so the list and the sparsity pattern
// need rebuilding only after a point has moved more than skin / 2.
struct AdhesionModel {
  AdhesionTerm term;
  std::vector<std::shared_ptr<const BasisTable>> tables;
  double skin;
};

class MechanicsSystem {
 public:
  explicit MechanicsSystem(std::vector<CellModel> cells, std::optional<AdhesionModel> adhesion = std::nullopt);

  int size() const { return size_; }
  int num_cells() const { return static_cast<int>(cells_.size()); }
  const CellModel& cell(int c) const { return cells_[c]; }
  int first_dof(int c) const { return offsets_[c]; }
  // dofs of the pressure of cell c, or -1 when it is imposed
  int pressure_dof(int c) const;
  // Which unknowns are differential (1: positions) or algebraic (0: pressures), for IDASetId.
  std::vector<double> differential_mask() const;
  const SparsePattern& pattern() const { return pattern_; }
  // Incremented whenever the pattern is rebuilt (contacts changed).
  int pattern_version() const { return pattern_version_; }

  // F(t, y, ydot).
  void residual(double t, const double* y, const double* ydot, double* F) const;

  // The matrix  alpha dF/dX + beta dF/dXdot + dF/dP  in CSR pattern order (values only).
  //   IDA's Jacobian dF/dy + c_j dF/dydot:        alpha = 1, beta = c_j;
  //   the velocity system of a given X (d/d(Xdot, P) of F, which is linear in them):
  //                                               alpha = 0, beta = 1.
  void matrix(double t, const double* y, const double* ydot, double alpha, double beta, double* values) const;

  // Replaces a cell's tension field (one value per quadrature point), e.g. after a
  // reparametrisation moved the mesh relative to the material.
  void set_tension(int c, std::vector<double> gamma_at_points);

  // The contact list is valid while no control vertex has moved skin / 2 since it was built
  // (surface points are convex combinations of control points: they moved no more).
  // contact_margin(y) = 0.45 skin - that displacement is an event function: integrators stop
  // before the list expires, and update_contacts rebuilds it once the displacement exceeds
  // 0.4 skin (or always with force). Returns true when the sparsity pattern changed, after
  // which integrators must rebuild their matrix and linear solver.
  bool update_contacts(const double* y, bool force = false);
  double contact_margin(const double* y) const;
  // Adds the adhesion gradient to F and alpha times its Hessian to values (either may be
  // null), over the current contact list; residual() and matrix() call it, and so does the
  // Euler step, which has its own conservative part.
  void add_adhesion(const double* y, double* F, double alpha, double* values) const;
  const std::vector<ElementPair>& contacts() const { return pairs_; }
  double adhesion_energy(const double* y) const;
  // Each cell's share of the adhesion energy (half of every pair energy it takes part in).
  std::vector<double> adhesion_energy_shares(const double* y) const;
  // Energy-equivalent contact area of each cell: sum over partners J of W_IJ / (2 pi zeta_min),
  // the area a flat patch at the optimal separation d* would need to bind with the same
  // energy (zeta of paper Eq. 37; docs/output-format.md). Zero without adhesion.
  std::vector<double> contact_areas(const double* y) const;

  // Per-cell observables of a state.
  double volume(int c, const double* y) const;
  double energy(int c, const double* y) const;  // tension + bending
  double area(int c, const double* y) const;

 private:
  void assemble_cell(int c, double t, const double* y, const double* ydot, double* F, double alpha,
                     double beta, double* values) const;

  void build_pattern();

  std::vector<CellModel> cells_;
  std::vector<int> offsets_;
  int size_ = 0;
  SparsePattern pattern_;
  std::optional<AdhesionModel> adhesion_;
  std::vector<ElementPair> pairs_;
  std::vector<double> y_at_contacts_;  // state at the last contact-list build
  int pattern_version_ = 0;
};

}  // namespace activesurf
