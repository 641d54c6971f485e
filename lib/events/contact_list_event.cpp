#include "events/contact_list_event.hpp"

namespace activesurf {

std::vector<Event::RootFunction> ContactListEvent::root_functions(const CellPopulation& cells) {
  if (!cells.system->has_adhesion()) return {};
  const MechanicsSystem* system = cells.system.get();
  return {[system](const double* y) { return system->contact_margin(y); }};
}

std::optional<EventOutcome> ContactListEvent::apply(double, CellPopulation& cells) {
  cells.system->update_contacts(cells.y.data());
  return std::nullopt;
}

}  // namespace activesurf
