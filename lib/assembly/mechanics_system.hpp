#pragma once
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "assembly/block_pattern.hpp"
#include "assembly/cell_event_function.hpp"
#include "assembly/cell_model.hpp"
#include "assembly/layout.hpp"
#include "geometry/contact_search.hpp"
#include "model/adhesion_term.hpp"
#include "model/incremental_dissipation.hpp"

namespace activesurf {

// Cell-cell adhesion (paper Eq. 16): the pair term, the interaction quadrature rule (its own,
// independent of the mechanics rule) and the skin margin of the contact list: element pairs
// within cut-off + skin are kept, so the list and the sparsity pattern need rebuilding only
// after a point has moved more than skin / 2.
//
// Optionally a cell's surface also repels itself where it folds: the repulsive part of the
// same potential (AdhesionPotential::repulsive_part) between element pairs of one cell that
// lie more than self_exclusion() apart along the surface (find_self_contact_pairs). The
// exclusion is 2 r_min: a surface bent to a radius of curvature rho >= r_min / 2 brings no
// two points that far apart along it closer than r_min in space (a U-turn of radius r_min / 2
// has its ends r_min apart after an arc of pi r_min / 2), so only folds tighter than that feel
// it; the margin covers the element graph's approximation of surface distances.
struct AdhesionModel {
  AdhesionTerm term;
  QuadratureRule rule;
  double skin;
  std::optional<AdhesionTerm> self_repulsion = std::nullopt;
  double self_exclusion() const { return 2 * term.potential().r_min(); }
};

// The discrete virtual-work equations of all cells as the residual of a DAE (docs/design.md §2):
//   F_X = M(X) Xdot + grad E(X) - P grad V(X)                        (3 rows per vertex)
//   F_P = grad V(X) . Xdot - V0'(t) + (V(X) - V0(t)) / tau_V        (one row per constrained cell)
// and, for the semi-implicit Euler step, the same energies with the incremental dissipation
// (step_residual). Cells are the unit: each has a stable id, its own contiguous unknowns
// (control positions x, y, z of vertex 0, 1, ..., then the pressure when it is constrained;
// an imposed pressure is a constant), its own Jacobian block (CellOperator); adhesion between
// cells adds coupling blocks (the pair terms). Cells may be added and removed between
// integrator runs: the layout epoch changes and every consumer rebuilds from the new layout.
// Evaluations reuse internal buffers: one integrator at a time per system (not thread-safe).
class MechanicsSystem {
 public:
  explicit MechanicsSystem(std::optional<AdhesionModel> adhesion = std::nullopt);
  explicit MechanicsSystem(std::vector<CellModel> cells, std::optional<AdhesionModel> adhesion = std::nullopt);
  ~MechanicsSystem();

  // Adds a cell; returns its id (the next unused one, or `id` when given: it must not be below
  // any id this system has handed out, so ids are never reused). The new cell's unknowns follow
  // the existing ones. Adding or removing a cell changes the layout (a new epoch) and clears
  // the contact list: call update_contacts(y, true) with the new state before evaluating.
  CellId add_cell(CellModel model, CellId id = -1);
  void remove_cell(CellId id);
  // Gives cell `id` another model (a new control mesh after remeshing), keeping its id and its
  // place in the layout; the layout changes as with add_cell.
  void replace_cell(CellId id, CellModel model);

  const Layout& layout() const { return layout_; }
  std::uint64_t layout_epoch() const { return layout_.epoch; }
  int size() const { return layout_.size(); }
  int num_cells() const { return layout_.num_cells(); }
  // Cells by their position in the layout (0 .. num_cells - 1), or by id.
  const CellModel& cell(int c) const { return cells_[c]->model; }
  CellId cell_id(int c) const { return layout_.ids[c]; }
  int index_of(CellId id) const { return layout_.index_of(id); }
  int first_dof(int c) const { return layout_.offsets[c]; }
  // Dof of the pressure of cell c, or -1 when it is imposed.
  int pressure_dof(int c) const { return layout_.pressure_dofs[c]; }
  // Which unknowns are differential (1: positions) or algebraic (0: pressures), for IDASetId.
  std::vector<double> differential_mask() const;

  // The Jacobian's structure: per-cell blocks, coupling blocks and the global CSR pattern.
  // Built when first asked for after a change (a system only searched for contacts, such as
  // the whole system of a distributed run, never holds one: a sheet's is ~0.1-0.3 GB).
  const SparsePattern& pattern() const { return block_pattern()->global(); }
  std::shared_ptr<const BlockPattern> block_pattern() const;
  // Incremented whenever the pattern changes (cells, or contacts that couple other vertices).
  int pattern_version() const { return pattern_version_; }
  // How often the contact list has been searched (a measure of the skin's cost).
  long contact_builds() const { return contact_builds_; }

  // F(t, y, ydot).
  void residual(double t, const double* y, const double* ydot, double* F) const;
  // The matrix  alpha dF/dX + beta dF/dXdot + dF/dP  in CSR pattern order (values only).
  //   IDA's Jacobian dF/dy + c_j dF/dydot:        alpha = 1, beta = c_j;
  //   the velocity system of a given X (d/d(Xdot, P) of F, which is linear in them):
  //                                               alpha = 0, beta = 1.
  void matrix(double t, const double* y, const double* ydot, double alpha, double beta, double* values) const;

  // The semi-implicit Euler step in the new state u = (X^{n+1}, P^{n+1}) with one incremental
  // dissipation per evaluated cell (layout order): G_X = d(Phi + E + W)/dX - P grad V, G_P = V - V0(t),
  // and its Jacobian dG/du. The energies are the same terms as in residual().
  void step_residual(double t, const double* u, const std::vector<IncrementalDissipation>& phi, double* G) const;
  void step_matrix(double t, const double* u, const std::vector<IncrementalDissipation>& phi, double* values) const;

  // Ghost cells (the distributed system, docs/design.md §4): the cells from layout position
  // `evaluated` on are copies of other ranks' cells, present only as adhesion partners. Their
  // own terms are not evaluated, contact pairs between two ghosts are not kept, and their
  // residual rows and matrix rows are incomplete (not to be used). Default: every cell.
  // Takes effect at the next update_contacts.
  void set_evaluated_cells(int evaluated);
  int evaluated_cells() const { return evaluated_ < 0 ? num_cells() : evaluated_; }

  // Replaces a cell's tension field (one value per quadrature point), e.g. after a
  // reparametrisation moved the mesh relative to the material.
  void set_tension(int c, std::vector<double> gamma_at_points);

  // The contact list is valid while no control vertex has moved skin / 2 since it was built
  // (surface points are convex combinations of control points: they moved no more).
  // contact_margin(y) = 0.45 skin - that displacement is an event function: integrators stop
  // before the list expires, and update_contacts rebuilds it once the displacement exceeds
  // 0.4 skin (or always with force, or when the cells changed). Returns true when the sparsity
  // pattern changed, after which integrators must rebuild their matrix and linear solver.
  bool update_contacts(const double* y, bool force = false);
  double contact_margin(const double* y) const;
  // contact_margin's parts: the motion it allows (0.45 skin; 1 without adhesion), and how far
  // cell c's control points (x: her dofs) moved since the list was built (0 before); and the
  // two as a cell event function (the system must outlive it).
  double contact_allowance() const;
  double moved_since_contacts(int c, const double* x) const;
  CellEventFunction contact_event_function() const;
  // Adds the adhesion gradient to F and alpha times its Hessian to the blocks (either may be
  // null), over the current contact list (with the self-contacts, when the model has them).
  void add_adhesion(const double* y, double* F, double alpha, BlockValues* blocks) const;
  // The contact list: pairs of two cells (cell_i < cell_j) and self-contacts (cell_i = cell_j).
  const std::vector<ElementPair>& contacts() const { return pairs_; }
  bool has_adhesion() const { return adhesion_.has_value(); }
  const std::optional<AdhesionModel>& adhesion_model() const { return adhesion_; }
  double adhesion_energy(const double* y) const;
  // The self-repulsion energy of all cells over the current self-contacts (0 without).
  double self_repulsion_energy(const double* y) const;
  // Each cell's share of the adhesion energy between cells (half of every pair energy it
  // takes part in).
  std::vector<double> adhesion_energy_shares(const double* y) const;
  // A cell's energy-equivalent contact area from its share of the adhesion energy
  // (adhesion_energy_shares): sum over partners J of W_IJ / (2 pi zeta_min), the area a flat
  // patch at the optimal separation d* would need to bind with the same energy (zeta of paper
  // Eq. 37; docs/output-format.md). Zero without adhesion.
  double contact_area_of_share(double share) const;

  // Per-cell observables of a state.
  double volume(int c, const double* y) const;
  double energy(int c, const double* y) const;  // the energy terms (tension + bending)
  double area(int c, const double* y) const;

 private:
  struct CellEntry {
    CellModel model;
    std::shared_ptr<const CellPattern> pattern;
    std::shared_ptr<const BasisTable> interaction_table;  // with adhesion
  };
  std::unique_ptr<CellEntry> make_entry(CellModel model);
  void rebuild_layout();
  // The interaction points of every element in contact at state y, with their second
  // derivatives, computed only when y differs from the last call's (curvature_sums: whether
  // the pair loop will accumulate the Hessian's curvature sums).
  void prepare_interaction_elements(const double* y, bool curvature_sums) const;
  void build_pattern();
  // Adds the cross block of a self-contact of cell c (controls cI, cJ) and its transpose.
  void add_self_coupling(int c, std::span<const int> cI, std::span<const int> cJ, double alpha, const CouplingBlock& cb,
                         double* coupling, double* own) const;
  void assemble(double t, const double* y, const double* ydot, const std::vector<IncrementalDissipation>* phi,
                double* F, double alpha, double beta, double* values) const;

  std::vector<std::unique_ptr<CellEntry>> cells_;
  Layout layout_;
  CellId next_id_ = 0;
  std::optional<AdhesionModel> adhesion_;
  // Shared per topology (mesh), so equal cells share patterns and interaction tables.
  std::map<std::pair<const TriangleMesh*, bool>, std::shared_ptr<const CellPattern>> pattern_cache_;
  std::map<const TriangleMesh*, std::shared_ptr<const BasisTable>> table_cache_;
  // The coupling blocks of the contact list (for the layout of layout epoch couplings_epoch_),
  // and the pattern made of them, once asked for.
  std::vector<CouplingBlock> couplings_;
  std::optional<std::uint64_t> couplings_epoch_;
  mutable std::shared_ptr<const BlockPattern> blocks_;
  std::vector<ElementPair> pairs_;
  std::vector<double> y_at_contacts_;  // state at the last contact-list build
  int pattern_version_ = 0;
  long contact_builds_ = 0;
  int evaluated_ = -1;  // -1: every cell
  struct Workspace;
  std::unique_ptr<Workspace> work_;  // buffers reused between evaluations
};

}  // namespace activesurf
