#pragma once
#include <mpi.h>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "events/cell_population.hpp"
#include "events/contact_list_event.hpp"
#include "events/division_event.hpp"
#include "events/event.hpp"
#include "events/remeshing_event.hpp"
#include "events/reparametrisation_event.hpp"
#include "integrators/integrator.hpp"
#include "io/trajectory_file.hpp"
#include "simulation/rest_criterion.hpp"
#include "simulation/scenario.hpp"

namespace activesurf {

class DistributedSystem;
class ReplicatedStateIntegrator;

// Runs a scenario: integrates to every output time (IDA stop times or Euler steps), writes
// a trajectory frame there (HDF5 + XDMF sidecar), stops at t_end or at equilibrium (the
// shape at rest: no cell's limit surface moves normal to itself, rigid motion removed,
// faster than the scenario's tolerance; or no reported observable changing faster than its
// rate tolerance). Events (lib/events: Event) stop the integrator in
// between, in this order: an expiring contact list (adhesion), division (with growth, at every
// division time each dividing cell is replaced by its two daughters: a new layout),
// reparametrisation of a distorted mesh, then remeshing where that is not enough; events due
// at an output time are handled before its frame. Where an event changed the state the
// integrator restarts from it.
// After every frame the limit surfaces are checked for intersections (with themselves or
// another cell): a run that intersects stops there, the offending frame saved. A solver
// failure leaves every frame written so far in the file and is reported with the time reached;
// so does a frame that cannot be written (full disk): the earlier frames stay readable.
class Simulation {
 public:
  explicit Simulation(Scenario scenario);

  // Runs with the cells distributed over the ranks of `comm` (IDA or the Euler reference,
  // both with GMRES and the per-rank preconditioner): every rank calls run() with the same scenario; the state is integrated distributed and
  // gathered at outputs and events, which every rank handles alike; rank 0 alone writes the
  // trajectory, which is that of a serial run (docs/user-guide.md, Running on several ranks).
  void distribute_over(MPI_Comm comm);
  bool writes_output() const { return rank_ == 0; }

  // Continue from a frame of an earlier run of the same scenario: the cells living in that
  // frame (after divisions: the daughters, rebuilt from their lineage and the scenario's
  // founders), their positions and pressures.
  void restart_from(const std::string& h5_path, int frame);

  struct Progress {
    double time, t_end;
    long steps;
  };
  struct Outcome {
    enum Status { reached_end, equilibrium, solver_failure, surfaces_intersect, output_failure } status;
    std::string message;  // one line
  };
  Outcome run(const std::function<void(const Progress&)>& progress = {});

  const MechanicsSystem& system() const { return *cells_.system; }
  // The integrator's counters, continuing those of the restart source (when restarted).
  SolverStatistics statistics() const {
    SolverStatistics s = integrator_->statistics();
    s += earlier_;
    return s;
  }
  // Distributed runs: how often cells moved between ranks because the contact graph drifted
  // from the partition (ReplicatedStateIntegrator::repartitions); 0 otherwise.
  int repartitions() const;
  // An event of one's own, after the scenario's (call before run()).
  void add_event(std::unique_ptr<Event> event);
  // What the events did, in the order they did it: the time and a line each.
  struct LoggedEvent {
    double time;
    std::string description;
  };
  const std::vector<LoggedEvent>& event_log() const { return log_; }
  // The scenario's events' records, each in order.
  const std::vector<ReparametrisationRecord>& reparametrisations() const { return reparametrisation_->records(); }
  const std::vector<DivisionRecord>& divisions() const { return division_->records(); }
  const std::vector<RemeshRecord>& remeshes() const { return remeshing_->records(); }
  // Where each cell living now or earlier in this run comes from.
  const std::map<CellId, CellLineage>& lineage() const { return cells_.lineage; }
  // Doubtful settings found at construction (e.g. a potential narrower than the spacing of
  // the interaction points), one line each; the run goes ahead.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  // The output loop after the first frame: integrate, write, check, stop at rest or t_end.
  Outcome advance(const std::vector<double>& times,
                  const std::function<void(double)>& output, const std::function<void(const Progress&)>& progress);
  // The frame at t, every cell's on the writing rank (no cells elsewhere), from this rank's
  // cells' data; sets current_observables_ on every rank. Collective. surfaces: frame_surfaces.
  TrajectoryFrame frame_at(double t, const std::vector<double>& y, const std::vector<double>& yp,
                           const std::vector<Tessellation>& surfaces);
  // Distributed runs: the integrator and the cells' current distribution; null in serial runs.
  const ReplicatedStateIntegrator* replicated() const;
  const DistributedSystem* distributed() const;
  // The cells this rank computes frame data for: every cell, or (distributed) her own.
  std::vector<int> frame_cells() const;
  // Limit surfaces at state y of the frame cells; the other cells' left empty. One per cell.
  std::vector<Tessellation> frame_surfaces(const std::vector<double>& y);
  // The intersection guard at state y, each rank checking her own cells
  // (CellPopulation::crossings; `surfaces`: frame_surfaces, to which it adds the neighbours'):
  // "" or the first crossings (CellPopulation::describe), the same on every rank. Collective.
  std::string surface_crossings(const std::vector<double>& y, std::vector<Tessellation>& surfaces);
  // Who computes the events' and the guard's per-cell work: serially this process; distributed,
  // each cell's owner in the integrator's current distribution (before the first, and for
  // cells born since, rank id mod ranks: OwnersCompute).
  void share_work_by_owners();
  // At a stop of the integrator at t: offers every event the chance to act, and restarts the
  // integrator where one did; an outcome when an event stops the run (`times`: the frames
  // written so far).
  std::optional<Outcome> handle_events(double t, const std::vector<double>& times);
  // The earliest stop time any event asks for.
  double next_event_stop() const;
  // The integrator's root functions: every event's (layout independent).
  void set_event_functions();
  void make_integrator();
  // With a communicator: true on every rank when `ok` is false on any.
  bool failed_anywhere(bool ok) const;
  // Whether cells may get meshes other than their founder's icosphere (remeshing is on).
  bool remeshes_cells() const { return scenario_.remesh_aspect_ratio > 0; }
  // Replaces the system's cells by those of a restart frame (ids, lineage, state).
  void rebuild_from_frame(const TrajectoryFrame& f, const std::string& h5_path);
  // The output topology of cell c (its control mesh and limit-surface tessellation).
  TrajectoryWriter::CellTopology topology(int c);
  // The equilibrium test: the fastest normal, non-rigid motion of any cell's limit surface.
  // Collective.
  double shape_speed(const std::vector<double>& y, const std::vector<double>& yp);
  // The outcome at rest when either criterion holds at the frame just written at t.
  std::optional<Outcome> at_rest(double t);

  Scenario scenario_;
  MPI_Comm comm_ = MPI_COMM_NULL;  // distributed runs
  int rank_ = 0;
  CellPopulation cells_;
  std::unique_ptr<Integrator> integrator_;
  double t0_ = 0;
  SolverStatistics earlier_;  // the restart source's counters at its frame
  // In the order they act at a stop; the scenario's are also held by type for their records
  // (the contact list's, to tell it when the run is distributed).
  std::vector<std::unique_ptr<Event>> events_;
  ContactListEvent* contact_list_;
  ReparametrisationEvent* reparametrisation_;
  DivisionEvent* division_;
  RemeshingEvent* remeshing_;
  std::vector<LoggedEvent> log_;
  std::vector<std::string> warnings_;
  std::vector<Tessellation> last_surfaces_;  // of the last frame written (frame_surfaces)
  // The rate criterion's observables of the last frame written and of the one before it.
  RestObservables current_observables_, last_observables_;
};

}  // namespace activesurf
