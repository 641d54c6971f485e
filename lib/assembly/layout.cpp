#include "assembly/layout.hpp"

#include <algorithm>
#include <stdexcept>

namespace activesurf {

int Layout::index_of(CellId id) const {
  const auto it = std::find(ids.begin(), ids.end(), id);
  if (it == ids.end()) throw std::out_of_range("no cell with id " + std::to_string(id) + " in the system");
  return static_cast<int>(it - ids.begin());
}

bool Layout::contains(CellId id) const { return std::find(ids.begin(), ids.end(), id) != ids.end(); }

void check_state_size(const Layout& layout, std::size_t size, const std::string& what) {
  if (size != static_cast<std::size_t>(layout.size()))
    throw std::invalid_argument(what + " has " + std::to_string(size) + " entries, but the system's " +
                                std::to_string(layout.num_cells()) + " cells have " + std::to_string(layout.size()) +
                                " unknowns");
}

}  // namespace activesurf
