#pragma once
#include <Eigen/SparseCore>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "geometry/limit_tessellation.hpp"
#include "integrators/integrator.hpp"
#include "io/trajectory_file.hpp"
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

// Runs a scenario: integrates to every output time (IDA stop times or Euler steps), writes
// a trajectory frame there (HDF5 + XDMF sidecar), stops at t_end or at equilibrium (the
// shape at rest: no cell's limit surface moves normal to itself, rigid motion removed,
// faster than the scenario's tolerance). Events stop the integrator in
// between: a distorted mesh (reparametrisation) and an expiring contact list (adhesion).
// After every frame the limit surfaces are checked for intersections (with themselves or
// another cell): a run that intersects stops there, the offending frame saved. A solver
// failure leaves every frame written so far in the file and is reported with the time reached;
// so does a frame that cannot be written (full disk): the earlier frames stay readable.
class Simulation {
 public:
  explicit Simulation(Scenario scenario);

  // Continue from a frame of an earlier run of the same scenario (same cells and meshes).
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
  // The events that changed the state (reparametrisations), in order.
  const std::vector<ReparametrisationEvent>& events() const { return events_; }
  // Doubtful settings found at construction (e.g. a potential narrower than the spacing of
  // the interaction points), one line each; the run goes ahead.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  // The output loop after the first frame: integrate, write, check, stop at rest or t_end.
  Outcome advance(const TrajectoryWriter& writer, const std::vector<double>& times,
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
  // After an integrator event: refresh the contact list, reparametrise if due.
  void handle_events(double t);
  // "" when the limit surfaces do not intersect, else a description of the first crossings.
  std::string intersections(const std::vector<Tessellation>& surfaces) const;
  // The integrator's event functions for the current cells (layout independent).
  void set_event_functions();
  // The equilibrium test: the fastest normal, non-rigid motion of any cell's limit surface.
  double shape_speed(const std::vector<double>& y, const std::vector<double>& yp);
  // Largest I_e (paper Eq. 29) over every cell's control triangles.
  double worst_mesh_quality(const double* y) const;

  Scenario scenario_;
  BuiltSystem built_;
  std::unique_ptr<Integrator> integrator_;
  double t0_ = 0;
  SolverStatistics earlier_;  // the restart source's counters at its frame
  double last_reparametrisation_ = 0;
  std::vector<ReparametrisationEvent> events_;
  std::vector<std::string> warnings_;
  std::map<CellId, LimitTessellator> tessellators_;  // per cell id (meshes fixed for a cell's life)
  std::map<CellId, Eigen::SparseMatrix<double>> limit_matrices_;  // the same: control -> limit points
  std::vector<Tessellation> last_surfaces_;  // of the last frame written
};

}  // namespace activesurf
