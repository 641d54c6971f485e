#include "integrators/integrator.hpp"

namespace activesurf {

void Integrator::set_cell_event_functions(const MechanicsSystem& system, const std::vector<CellEventFunction>& g) {
  std::vector<EventFunction> whole;
  for (const CellEventFunction& f : g) whole.push_back(on_whole_state(system, f));
  set_event_functions(std::move(whole));
}

}  // namespace activesurf
