#pragma once
#include <Eigen/SparseCore>
#include <mpi.h>

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "geometry/limit_tessellation.hpp"
#include "integrators/integrator.hpp"
#include "io/trajectory_file.hpp"
#include "simulation/cell_cycles.hpp"
#include "simulation/scenario.hpp"

namespace activesurf {

// A reparametrisation event, as data: when, and per cell what it did (the driver prints
// describe(); tests read the fields).
struct ReparametrisationEvent {
  double time = 0;
  struct Cell {
    CellId id;
    double max_I_before, max_I_after;  // worst triangle quality (paper Eq. 29) before and after
    int iterations;
    double volume_change, area_change;  // relative
    bool accepted;                      // false: the shape changed by more than 1e-3, mesh kept
  };
  std::vector<Cell> cells;
  std::string describe() const;  // one line
};

// A division event, as data: when, and per mother its daughters, the plane and the volumes.
struct DivisionEvent {
  double time = 0;
  struct Division {
    CellId mother;
    std::array<CellId, 2> daughters;  // [0] on the side of +normal
    Eigen::Vector3d normal;
    double mother_volume, cross_section;
    std::array<double, 2> daughter_volumes;
  };
  std::vector<Division> divisions;
  std::string describe() const;  // one line
};

// Triangles as the trajectory stores them: 3 vertex indices per triangle, one after another.
std::vector<int> flat_triangles(const std::vector<Triangle>& triangles);

// A remeshing event, as data: when, and per cell its mesh before and after.
struct RemeshEvent {
  double time = 0;
  struct Cell {
    CellId id;
    int vertices_before, vertices_after;
    double aspect_before, aspect_after;  // worst control-triangle aspect ratio (1 = equilateral)
    double volume_change;                // relative, of the limit surface
    bool on_icosphere;                   // refit on the cell's icosphere, or CGAL's remeshing
  };
  std::vector<Cell> cells;
  std::string describe() const;  // one line
};

// Runs a scenario: integrates to every output time (IDA stop times or Euler steps), writes
// a trajectory frame there (HDF5 + XDMF sidecar), stops at t_end or at equilibrium (the
// shape at rest: no cell's limit surface moves normal to itself, rigid motion removed,
// faster than the scenario's tolerance). Events stop the integrator in
// between: a distorted mesh (reparametrisation, then remeshing where that is not enough) and an
// expiring contact list (adhesion); events due at an output time are handled before its frame;
// with growth, the integrator also stops at every division time, where each dividing cell is
// replaced by its two daughters (a new layout; the integrators restart from it).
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

  const MechanicsSystem& system() const { return *built_.system; }
  // The integrator's counters, continuing those of the restart source (when restarted).
  SolverStatistics statistics() const {
    SolverStatistics s = integrator_->statistics();
    s += earlier_;
    return s;
  }
  // Distributed runs: how often cells moved between ranks because the contact graph drifted
  // from the partition (ReplicatedStateIntegrator::repartitions); 0 otherwise.
  int repartitions() const;
  // The events that changed the state (reparametrisations; divisions; remeshes), in order.
  const std::vector<ReparametrisationEvent>& events() const { return events_; }
  const std::vector<DivisionEvent>& divisions() const { return divisions_; }
  const std::vector<RemeshEvent>& remeshes() const { return remeshes_; }
  // Where each cell living now or earlier in this run comes from.
  const std::map<CellId, CellLineage>& lineage() const { return lineage_; }
  // Doubtful settings found at construction (e.g. a potential narrower than the spacing of
  // the interaction points), one line each; the run goes ahead.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  // The output loop after the first frame: integrate, write, check, stop at rest or t_end.
  Outcome advance(const std::vector<double>& times,
                  const std::function<void(double)>& output, const std::function<void(const Progress&)>& progress);
  // The limit-surface tessellation of every cell at state y (one per output: the frame and
  // the intersection guard share it).
  std::vector<Tessellation> limit_surfaces(const std::vector<double>& y);
  TrajectoryFrame frame_at(double t, const std::vector<double>& y, const std::vector<double>& yp,
                           const std::vector<Tessellation>& surfaces);
  // The limit-surface tessellator of cell c (made once per cell id).
  const LimitTessellator& tessellator(int c);
  // Applies the reparametrisation event if due, and says what it did.
  std::optional<ReparametrisationEvent> maybe_reparametrise(double t);
  // Remeshes the cells whose worst triangle exceeds the scenario's aspect-ratio threshold.
  std::optional<RemeshEvent> maybe_remesh(double t);
  // Cell `id` with the pressure control `pressure` on a fresh control mesh of the limit
  // surface of `old` at X: its model, control points and the worst aspect ratio of its net.
  // With a tension pattern, the material coordinates of the new points come from the nearest
  // point of `surface` (an old limit surface tessellated) in `material` (the old material
  // coordinates tessellated alike); without one, `material` is unused.
  struct CellOnMesh {
    CellModel model;
    Eigen::Matrix3Xd positions, material;
    double aspect_ratio = 0;
    bool on_icosphere = false;  // the founder's icosphere refitted (else CGAL's new mesh)
  };
  CellOnMesh remeshed_cell(const CellModel& old, const Eigen::Matrix3Xd& X, CellId id, const PressureControl& pressure,
                           const Tessellation& surface, const Tessellation& material);
  // After an integrator event: refresh the contact list, reparametrise if due, remesh if due.
  void handle_events(double t);
  // "" when the limit surfaces do not intersect, else a description of the first crossings.
  std::string intersections(const std::vector<Tessellation>& surfaces) const;
  // The integrator's event functions for the current cells (layout independent).
  void set_event_functions();
  void make_integrator();
  // Replaces the cells due at t by their daughters; an outcome when that cannot be done (the
  // daughters would intersect a cell; `times` are the frames written so far).
  std::optional<Outcome> divide(double t, const std::vector<double>& times);
  // With a communicator: true on every rank when `ok` is false on any.
  bool failed_anywhere(bool ok) const;
  // A fresh cell of founder `founder`'s parameters and mesh, and its unit-sphere points.
  const SphereCell& cell_template(int founder);
  // Whether cells may get meshes other than their founder's icosphere (remeshing is on).
  bool remeshes_cells() const { return scenario_.remesh_aspect_ratio > 0; }
  // Replaces the system's cells by those of a restart frame (ids, lineage, state).
  void rebuild_from_frame(const TrajectoryFrame& f, const std::string& h5_path);
  // The output topology of cell c, with its limit-surface tessellation.
  TrajectoryWriter::CellTopology topology(int c, const Tessellation& surface) const;
  // The equilibrium test: the fastest normal, non-rigid motion of any cell's limit surface.
  double shape_speed(const std::vector<double>& y, const std::vector<double>& yp);
  // Largest I_e (paper Eq. 29) over every cell's control triangles.
  double worst_mesh_quality(const double* y) const;
  // Largest aspect ratio over every cell's control triangles (the remeshing criterion).
  double worst_aspect_ratio_of_cells(const double* y) const;

  Scenario scenario_;
  MPI_Comm comm_ = MPI_COMM_NULL;  // distributed runs
  int rank_ = 0;
  BuiltSystem built_;
  std::unique_ptr<Integrator> integrator_;
  double t0_ = 0;
  SolverStatistics earlier_;  // the restart source's counters at its frame
  double last_reparametrisation_ = 0;
  std::vector<ReparametrisationEvent> events_;
  std::vector<DivisionEvent> divisions_;
  std::vector<RemeshEvent> remeshes_;
  std::map<CellId, double> remeshed_aspect_;  // worst aspect ratio of a cell's net after its last remesh
  std::map<CellId, CellLineage> lineage_;
  CellCycles cycles_;
  CellId next_cell_id_ = 0;
  std::map<int, SphereCell> templates_;  // per founder
  std::vector<std::string> warnings_;
  // Per cell id, for its current mesh (dropped when the cell is remeshed).
  std::map<CellId, LimitTessellator> tessellators_;
  std::map<CellId, Eigen::SparseMatrix<double>> limit_matrices_;  // the same: control -> limit points
  std::vector<Tessellation> last_surfaces_;  // of the last frame written
};

}  // namespace activesurf
