#pragma once
#include "events/event.hpp"

namespace activesurf {

// The adhesion's contact list (MechanicsSystem::update_contacts): its root function is the
// list's margin, so the integrator stops before the list expires, and at every stop the list
// is rebuilt if the cells have moved too far for it. A new list changes the residual by
// nothing (pairs enter and leave beyond the cut-off), only perhaps the Jacobian's pattern,
// which the integrators' linear solvers follow: it is not a change of state (no outcome).
class ContactListEvent : public Event {
 public:
  std::vector<RootFunction> root_functions(const CellPopulation& cells) override;
  std::optional<EventOutcome> apply(double t, CellPopulation& cells) override;
  // A distributed integrator keeps a contact list of its own (DistributedSystem) with its own
  // event, and the whole system's list is not used to integrate: it then asks for no stops
  // (each would gather the state and search every cell on every rank) and is brought up to
  // date at the stops the run makes anyway (outputs, other events), where it is read.
  void stop_the_integrator(bool stops) { stops_ = stops; }

 private:
  bool stops_ = true;
};

}  // namespace activesurf
