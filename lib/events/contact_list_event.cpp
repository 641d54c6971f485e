#include "events/contact_list_event.hpp"

namespace activesurf {

std::vector<Event::RootFunction> ContactListEvent::root_functions(const CellPopulation& cells) {
  if (!stops_ || !cells.system->has_adhesion()) return {};
  return {cells.system->contact_event_function()};
}

std::optional<EventOutcome> ContactListEvent::apply(double, CellPopulation& cells) {
  cells.system->update_contacts(cells.y.data());
  return std::nullopt;
}

}  // namespace activesurf
