#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace activesurf {

// A cell's identity for its whole life: assigned when it is added to a system, never reused
// (a daughter of a division gets a new one), so per-cell state (events, output groups,
// material fields) is keyed by it rather than by the cell's position in the unknowns.
using CellId = std::int64_t;

// The current arrangement of the unknowns: the cells in dof order with their ids, the first
// dof of each (positions x, y, z of every control vertex, then the pressure when it is a
// dof), and an epoch that changes whenever cells are added or removed. Everything sized by
// the layout (integrator vectors, matrices, linear solvers, output groups) compares epochs
// and is rebuilt from scratch when they differ, never patched.
struct Layout {
  std::uint64_t epoch = 0;
  std::vector<CellId> ids;
  std::vector<int> offsets;         // per cell, and the total size at the end
  std::vector<int> pressure_dofs;   // per cell, -1 when the pressure is imposed

  int num_cells() const { return static_cast<int>(ids.size()); }
  int size() const { return offsets.empty() ? 0 : offsets.back(); }
  // Position of a cell in the layout; throws std::out_of_range naming the id when absent.
  int index_of(CellId id) const;
  bool contains(CellId id) const;
};

// Throws std::invalid_argument unless a state vector has the layout's size; `what` names it.
void check_state_size(const Layout& layout, std::size_t size, const std::string& what);

}  // namespace activesurf
