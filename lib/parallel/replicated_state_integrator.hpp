#pragma once
#include <mpi.h>

#include <functional>
#include <memory>
#include <vector>

#include "parallel/distributed_integrator.hpp"
#include "parallel/distributed_system.hpp"

namespace activesurf {

// An Integrator on the whole state of a MechanicsSystem that every rank holds (the run
// loop's view: output, events, divisions and the intersection guard work on the whole state,
// replicated), integrating with the cells distributed: each initialize() partitions the
// system's current cells over the ranks (partition_cells, along the system's contact list)
// and starts a distributed integrator (IDA or the Euler reference); after each advance the owned parts are gathered into
// the whole state on every rank. The distributed contact list has its own event (its margin),
// handled inside advance_to; the caller's event functions are evaluated on each rank's own
// cells (cell event functions) or on the gathered whole state.
// Rebalancing: when the caller's contact list (the whole system's) has changed, advance_to
// first asks better_partition whether the cells should move — the contact graph drifted away
// from the partition — and if so restarts the integration at the current state with the new
// owners (a fresh consistent start, as after a reparametrisation).
// Why replicated: output and restart then are those of a serial run whatever the rank count,
// and the run loop stays one; the price is a gather after each advance (O(unknowns) per
// rank), acceptable for tens to hundreds of cells, not for thousands (docs/performance.md).
class ReplicatedStateIntegrator : public Integrator {
 public:
  // The integrator started on each distribution (DistributedIdaIntegrator, DistributedEuler).
  using Factory = std::function<std::unique_ptr<DistributedIntegrator>(DistributedSystem&)>;
  ReplicatedStateIntegrator(MPI_Comm comm, const MechanicsSystem& system, Factory make_integrator);
  ~ReplicatedStateIntegrator() override;

  void initialize(double t0, const std::vector<double>& y0) override;
  bool advance_to(double t_out) override;
  // Whole-state event functions: each evaluation gathers the state first.
  void set_event_functions(std::vector<EventFunction> g) override;
  // Cell event functions (of `system`, the one this integrates): each rank evaluates them on
  // her own cells, and one reduction per function takes the maximum; no gather.
  void set_cell_event_functions(const MechanicsSystem& system, const std::vector<CellEventFunction>& g) override;
  double time() const override { return t_; }
  const std::vector<double>& state() const override { return y_; }
  const std::vector<double>& state_derivative() const override { return yp_; }
  SolverStatistics statistics() const override;
  // The current distribution (after initialize: started()).
  const DistributedSystem& distributed() const { return *distributed_; }
  bool started() const { return distributed_ != nullptr; }
  // How often advance_to moved cells between ranks (the partitions of initialize not counted).
  int repartitions() const { return repartitions_; }

 private:
  // The whole vector from every rank's owned part.
  void gather(const double* owned, std::vector<double>& whole) const;
  void pull();
  // Distributes the system's cells with these owners and starts integrating at (t0, y0).
  void start(double t0, const std::vector<double>& y0, std::vector<int> owners);
  // Moves cells (start) when better_partition finds the contact graph drifted; true then.
  bool rebalance();

  MPI_Comm comm_;
  const MechanicsSystem& system_;
  Factory make_integrator_;
  std::unique_ptr<DistributedSystem> distributed_;
  std::unique_ptr<DistributedIntegrator> inner_;
  std::vector<EventFunction> events_;
  std::vector<CellEventFunction> cell_events_;
  std::vector<double> y_, yp_, scratch_;
  // Allgatherv's layout of the owned parts (per rank, in rank order), fixed per partition.
  std::vector<int> counts_, displacements_;
  double t_ = 0;
  SolverStatistics banked_;
  int contacts_checked_ = -1;  // the system's pattern_version when rebalance last looked
  int repartitions_ = 0;
};

}  // namespace activesurf
