#pragma once
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "assembly/cell_event_function.hpp"
#include "events/cell_population.hpp"

namespace activesurf {

// What an event did at one stop of the integrator.
struct EventOutcome {
  std::string description;  // one line for the run's log
  // Non-empty: the run cannot go on (why, one line; the run ends as when surfaces intersect,
  // Simulation::Outcome::surfaces_intersect, its last frame the one before the stop).
  std::string stop;
};

// Something that happens to the cells between integrator steps (paper Secs. 2.3, 3.4):
// reparametrisation, remeshing, division, the contact list's refresh. The run loop stops the
// integrator where any event's root function falls through zero (IDA root finding; the Euler
// scheme checks after each step), at every event's next stop time and at every output time,
// and there offers each event, in order, the chance to act (apply). An event that acts
// changes the population (its state y, its cells) and says what it did; the loop then
// restarts the integrator from the changed state. An event that changes nothing returns no
// outcome, and the integration goes on as if it had not stopped (bit-identical after a
// root; a stop time shortens the one step that would pass it).
class Event {
 public:
  virtual ~Event() = default;
  using RootFunction = CellEventFunction;
  // Functions of the cells' states (bound - the largest of a measure of each cell: the cell
  // index is the population's system's at the time of the call, so they must read the
  // current cells, whatever they are) whose zero crossing may make the event due.
  virtual std::vector<RootFunction> root_functions(const CellPopulation&) { return {}; }
  // The next time at which the integrator must stop for this event (+infinity: none).
  virtual double next_stop(const CellPopulation&) const { return std::numeric_limits<double>::infinity(); }
  // The run starts (or restarts) at t0.
  virtual void begin(double /*t0*/) {}
  // At a stop at time t with the population's state current: act if due.
  virtual std::optional<EventOutcome> apply(double t, CellPopulation& cells) = 0;
};

}  // namespace activesurf
