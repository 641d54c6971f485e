#pragma once
#include <cstdint>
#include <limits>
#include <map>
#include <vector>

#include "events/cell_spec.hpp"

namespace activesurf {


// When the living cells divide (paper Sec. 3.4): each cell divides at birth + t_D, its own
// cycle time drawn from its id (GrowthSpec::cycle_time_of). Cells due within a relative
// 1e-9 of each other divide together; they are taken by increasing id and the daughters get
// the next unused ids in that order (mother a: a', a' + 1), so the ids, and hence every draw,
// are the same whatever the order in which a run handles them.
class CellCycles {
 public:
  explicit CellCycles(const GrowthSpec& growth);

  void add(std::int64_t id, double birth_time);
  void remove(std::int64_t id);
  bool dividing() const;  // growth with division
  double cycle_time(std::int64_t id) const;
  // The earliest division time of a living cell; +infinity when no cell divides.
  double next_division() const;
  // The cells that divide at t (t = next_division()), by increasing id.
  std::vector<std::int64_t> due(double t) const;

 private:
  GrowthSpec growth_;
  std::map<std::int64_t, double> division_time_;  // living cells
};

// The number of cells living at t_end when `founders` cells (ids 0 .. founders - 1, born at
// 0) grow and divide as CellCycles says; counting stops once it exceeds `cap`.
long cells_at(const GrowthSpec& growth, int founders, double t_end, long cap);

}  // namespace activesurf
