#pragma once
#include <mpi.h>

#include <initializer_list>
#include <memory>
#include <optional>
#include <vector>

#include "assembly/cell_event_function.hpp"
#include "assembly/mechanics_system.hpp"

namespace activesurf {

// The mechanics of cells distributed over the ranks of a communicator (docs/design.md §4): every
// rank owns whole cells, and holds, as ghosts, copies of the other ranks' cells that may
// adhere to hers. Its unknowns — the "owned vector", the local part of a parallel N_Vector —
// are its cells' dofs (positions, then pressure) in increasing cell index. Every rank knows
// every cell's model and owner (replicated: models are small and share meshes and tables);
// states are distributed.
//
// Locally it is a MechanicsSystem of the owned cells followed by the ghosts, with the ghosts
// not evaluated (MechanicsSystem::set_evaluated_cells): the owned rows of its residual and
// Jacobian are exactly those of the serial system, ghosts' positions being exchanged before
// every evaluation. A pair of cells on two ranks is evaluated on both, each keeping her own
// rows: no reverse communication, at twice the pair work for contacts across ranks.
//
// Ghosts are the cells whose control-point bounding boxes come within the contact search
// radius (cut-off + skin) of an owned cell's box; they are chosen again whenever the contact
// list is rebuilt, which happens on every rank at once (the skin test is global).
//
// Every member function that takes a state is collective: all ranks call it.
class DistributedSystem {
 public:
  // `cells` and `owners` in cell index order (the serial layout's order).
  DistributedSystem(MPI_Comm comm, std::vector<CellModel> cells, std::vector<int> owners,
                    std::optional<AdhesionModel> adhesion);
  ~DistributedSystem();
  DistributedSystem(const DistributedSystem&) = delete;
  DistributedSystem& operator=(const DistributedSystem&) = delete;

  MPI_Comm comm() const { return comm_; }
  int rank() const { return rank_; }
  int ranks() const { return ranks_; }
  int num_cells() const { return static_cast<int>(cells_.size()); }
  int owner(int cell) const { return owners_[cell]; }
  // The cells this rank owns (increasing indices), their first dof in the owned vector, and
  // its length.
  const std::vector<int>& owned_cells() const { return owned_; }
  int owned_offset(int k) const { return local_->first_dof(k); }
  int owned_size() const { return owned_size_; }
  long global_size() const { return global_size_; }
  // Cell indices of the current ghosts (increasing).
  const std::vector<int>& ghost_cells() const { return ghosts_; }
  // The local system (owned cells, then ghosts): its owned rows are the serial rows.
  const MechanicsSystem& local() const { return *local_; }
  // Which unknowns of the owned vector are differential (1) or algebraic (0).
  std::vector<double> differential_mask() const;

  // Rebuilds the ghosts and the contact list when any rank's list has expired (or always
  // with force); true when this rank's local pattern changed (its matrix and preconditioner
  // must be rebuilt).
  bool update_contacts(const double* y, bool force = false);
  // Incremented whenever update_contacts changed this rank's local pattern.
  long pattern_epoch() const { return pattern_epoch_; }
  // Carries the values of matrices of the local pattern as it was at `epoch` (in the
  // pattern's order, as matrix() writes them) onto the current pattern, by global column:
  // entries of both patterns keep their values, entries new to it are 0 (a contact enters the
  // list at the search radius, beyond the potential's cut-off, where it couples nothing),
  // entries no longer in it are dropped; ghost rows are 0. So a matrix assembled before a
  // contact change stays the Jacobian it was, now on the new pattern, without a new assembly.
  // True when carried (or nothing changed); false when `epoch` is older than the last change
  // (values of an older pattern are not kept). Releases the old pattern. Local.
  bool carry_over(long epoch, std::initializer_list<std::vector<double>*> matrices);
  // The smallest contact margin over all ranks (the event function of the skin).
  double contact_margin(const double* y);

  // The owned rows of F(t, y, ydot).
  void residual(double t, const double* y, const double* ydot, double* F);
  // The owned rows of alpha dF/dy + beta dF/dydot, as values of the local pattern (the
  // ghosts' rows are left incomplete).
  void matrix(double t, const double* y, const double* ydot, double alpha, double beta, std::vector<double>& values);
  // The semi-implicit Euler step (MechanicsSystem::step_residual, step_matrix) at the new
  // state u (owned): owned rows, one incremental dissipation per owned cell.
  void step_residual(double t, const double* u, const std::vector<IncrementalDissipation>& phi, double* G);
  void step_matrix(double t, const double* u, const std::vector<IncrementalDissipation>& phi,
                   std::vector<double>& values);
  // w = (A + c B) v for matrices A, B of the current local pattern (B may be null); v and w
  // are owned vectors.
  void multiply(const std::vector<double>& A, const std::vector<double>* B, double c, const double* v, double* w);
  // The pressure dofs of the owned vector (their columns are dF/dP).
  std::vector<int> owned_pressure_dofs() const;

  // The global numbering of the unknowns (the serial layout's: cells in index order) against
  // the local one (owned cells, then ghosts): global_dof of a local dof, and local_dof of a
  // global one (-1 when its cell is neither owned nor a ghost here).
  long global_dof(int local) const;
  int local_dof(long global) const;
  // The cell a global dof belongs to.
  int cell_of_global_dof(long global) const;
  // The first global dof of a cell (num_cells() gives the total).
  long global_first_dof(int cell) const { return global_first_[cell]; }
  // The ranks this one exchanges ghosts with (increasing): those owning a ghost of ours, which
  // are those holding one of our cells as a ghost.
  std::vector<int> neighbour_ranks() const;
  // An owned vector into a local one, the ghosts' entries received from their owners.
  // Collective over the neighbours.
  void exchange_ghosts(const double* owned, std::vector<double>& local) { exchange(owned, local); }

 private:
  void rebuild_local();
  void choose_ghosts(const double* y);
  void exchange(const double* owned, std::vector<double>& local);

  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  std::vector<CellModel> cells_;
  std::vector<int> owners_;
  std::optional<AdhesionModel> adhesion_;
  std::vector<int> owned_, ghosts_;
  int owned_size_ = 0;
  long global_size_ = 0;
  std::vector<long> global_first_;  // per cell, and the total last: the global layout
  std::unique_ptr<MechanicsSystem> local_;
  // Exchange plan: per neighbouring rank, the owned cells it needs from us and the ghosts it
  // sends us (cell indices, increasing, so both sides pack and unpack in the same order), as
  // runs (first dof in the local vector, dofs) and the message buffers, all made once per
  // contact rebuild: exchanges run in every residual and every GMRES product.
  struct Neighbour {
    int rank;
    std::vector<int> send, receive;
    std::vector<std::pair<int, int>> send_runs, receive_runs;
    std::vector<double> out, in;
  };
  // The runs and buffers of the plan for the current local layout.
  void locate_plan();
  // y and ydot (owned) into y_local_ and ydot_local_ (ghost positions exchanged, ghost rates 0).
  void local_state(const double* y, const double* ydot);
  std::vector<Neighbour> plan_;
  bool contacts_built_ = false;
  long pattern_epoch_ = 0;
  // The local pattern before its last change (shared with whoever still holds it, such as a
  // kept preconditioner) and the global numbers of its local dofs: what carry_over needs to
  // move values onto the new pattern.
  struct PreviousPattern {
    long epoch = -1;
    std::shared_ptr<const BlockPattern> pattern;
    std::vector<long> global_dofs;
  };
  std::vector<long> global_dofs_of_local() const;
  PreviousPattern previous_;
  std::vector<double> y_local_, ydot_local_, v_local_, F_local_;
};

// A whole system's cells as the graph a partition follows: each cell's weight (its
// control-vertex count) and the cell pairs of its contact list (i < j, once each).
struct CellGraph {
  std::vector<int> weights;
  std::vector<std::pair<int, int>> contacts;
};
CellGraph cell_graph(const MechanicsSystem& whole);
// The owners partition_cells gives a whole system's cells on `ranks` ranks, along its graph.
std::vector<int> partition_along_contacts(const MechanicsSystem& whole, int ranks);

// The cells of a whole (replicated) system distributed over `comm` with the given owners (or
// partitioned along its contact list, partition_cells): their models as they are now; call
// update_contacts with the owned state before evaluating.
std::unique_ptr<DistributedSystem> distribute_cells(MPI_Comm comm, const MechanicsSystem& whole,
                                                    std::vector<int> owners);
std::unique_ptr<DistributedSystem> distribute_cells(MPI_Comm comm, const MechanicsSystem& whole);
// This rank's part (its owned cells' dofs) of a vector of the whole system.
std::vector<double> owned_part(const MechanicsSystem& whole, const DistributedSystem& d, const double* full);
// The same for the local system (owned cells, then ghosts): what d.local() evaluates.
std::vector<double> local_part(const MechanicsSystem& whole, const DistributedSystem& d, const double* full);
// A cell event function of the whole system whose cells d distributes, evaluated on this
// rank's owned cells (owned: the owned vector) and reduced over the ranks (max): the value on
// the whole state, without gathering it. Collective.
double on_owned_cells(const DistributedSystem& d, const CellEventFunction& f, const double* owned);

}  // namespace activesurf
