#include "events/contact_list_event.hpp"

namespace activesurf {

std::vector<Event::RootFunction> ContactListEvent::root_functions(const CellPopulation& cells) {
  if (!stops_ || !cells.system->has_adhesion()) return {};
  const MechanicsSystem* system = cells.system.get();
  return {{system->contact_allowance(), [system](int c, const double* x) { return system->moved_since_contacts(c, x); }}};
}

std::optional<EventOutcome> ContactListEvent::apply(double, CellPopulation& cells) {
  cells.system->update_contacts(cells.y.data());
  return std::nullopt;
}

}  // namespace activesurf
