#pragma once
#include <functional>
#include <memory>
#include <string>

#include "integrators/integrator.hpp"
#include "io/trajectory_file.hpp"
#include "simulation/scenario.hpp"

namespace activesurf {

// Runs a scenario: integrates to every output time (IDA stop times or Euler steps), writes
// a trajectory frame there (HDF5 + XDMF sidecar), stops at t_end or at equilibrium (max
// control-vertex speed below the scenario's tolerance). A solver failure leaves every frame
// written so far in the file and is reported with the time reached.
class Simulation {
 public:
  explicit Simulation(Scenario scenario);

  // Continue from a frame of an earlier run of the same scenario (same cells and meshes).
  void restart_from(const std::string& h5_path, int frame);

  struct Progress {
    double time, t_end;
    long steps;
  };
  // Returns a one-line reason for stopping.
  std::string run(const std::function<void(const Progress&)>& progress = {});

  const MechanicsSystem& system() const { return *built_.system; }
  SolverStatistics statistics() const { return integrator_->statistics(); }

 private:
  TrajectoryFrame frame_at(double t, const std::vector<double>& y, const std::vector<double>& yp) const;

  Scenario scenario_;
  BuiltSystem built_;
  std::unique_ptr<Integrator> integrator_;
  double t0_ = 0;
};

}  // namespace activesurf
