#pragma once
#include <functional>
#include <string>
#include <vector>

#include "assembly/cell_event_function.hpp"

namespace activesurf {

// Counters every integrator reports; not every field applies to every method (zero then).
struct SolverStatistics {
  long steps = 0;
  long residual_evaluations = 0;
  long jacobian_evaluations = 0;
  long linear_setups = 0;          // factorisations of the Newton matrix
  long nonlinear_iterations = 0;
  long nonlinear_failures = 0;
  long error_test_failures = 0;
  long linear_iterations = 0;      // Krylov iterations (zero for direct solvers)
  double last_step = 0;
  std::string summary() const;
  // Adds the counters (not last_step) of an earlier stretch of the run.
  SolverStatistics& operator+=(const SolverStatistics& other);
};

// Integrates the mechanics DAE from a state to later physical times. The state is the
// vector of unknowns y of MechanicsSystem (positions, then constrained pressures), and its
// time derivative.
class Integrator {
 public:
  virtual ~Integrator() = default;
  // (Re)starts at t0 from y0; computes a consistent ydot (and constrained pressures).
  virtual void initialize(double t0, const std::vector<double>& y0) = 0;
  // Advances to exactly t_out (t_out > current time), or stops earlier where an event
  // function crosses zero from above; returns true then (time() is the event time).
  virtual bool advance_to(double t_out) = 0;
  // Event functions g_k(y): an event fires when one of them goes from positive to negative
  // (IDA root finding; the Euler scheme checks after each step).
  using EventFunction = StateFunction;
  virtual void set_event_functions(std::vector<EventFunction> g) = 0;
  // Event functions of the cells of `system` (the state is laid out as it is), in place of
  // set_event_functions: by default each evaluated over the whole state (on_whole_state); a
  // distributed integrator evaluates each over its rank's own cells and reduces the maximum,
  // without gathering the state.
  virtual void set_cell_event_functions(const MechanicsSystem& system, const std::vector<CellEventFunction>& g);
  virtual double time() const = 0;
  virtual const std::vector<double>& state() const = 0;
  virtual const std::vector<double>& state_derivative() const = 0;
  virtual SolverStatistics statistics() const = 0;
};

}  // namespace activesurf
