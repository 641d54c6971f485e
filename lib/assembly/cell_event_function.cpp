#include "assembly/cell_event_function.hpp"

#include <algorithm>
#include <limits>

#include "assembly/mechanics_system.hpp"

namespace activesurf {

StateFunction on_whole_state(const MechanicsSystem& system, CellEventFunction f) {
  return [&system, f = std::move(f)](const double* y) {
    double largest = -std::numeric_limits<double>::infinity();
    for (int c = 0; c < system.num_cells(); ++c) largest = std::max(largest, f.measure(c, y + system.first_dof(c)));
    return f.bound - largest;
  };
}

}  // namespace activesurf
