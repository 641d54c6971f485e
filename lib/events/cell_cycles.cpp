#include "events/cell_cycles.hpp"

#include <algorithm>
#include <cmath>

#include "events/cell_spec.hpp"

namespace activesurf {

CellCycles::CellCycles(const GrowthSpec& growth) : growth_(growth) {}

bool CellCycles::dividing() const { return growth_.divides(); }

double CellCycles::cycle_time(std::int64_t id) const { return growth_.cycle_time_of(static_cast<std::uint64_t>(id)); }

void CellCycles::add(std::int64_t id, double birth_time) {
  division_time_[id] = dividing() ? birth_time + cycle_time(id) : std::numeric_limits<double>::infinity();
}

void CellCycles::remove(std::int64_t id) { division_time_.erase(id); }

double CellCycles::next_division() const {
  double next = std::numeric_limits<double>::infinity();
  for (const auto& [id, t] : division_time_) next = std::min(next, t);
  return next;
}

std::vector<std::int64_t> CellCycles::due(double t) const {
  std::vector<std::int64_t> out;
  const double tolerance = 1e-9 * std::max(1.0, std::abs(t));
  for (const auto& [id, when] : division_time_)
    if (when <= t + tolerance) out.push_back(id);  // the map iterates by increasing id
  return out;
}

long cells_at(const GrowthSpec& growth, int founders, double t_end, long cap) {
  CellCycles cycles(growth);
  for (int k = 0; k < founders; ++k) cycles.add(k, 0.0);
  long living = founders;
  std::int64_t next_id = founders;
  for (double t = cycles.next_division(); t <= t_end && living <= cap; t = cycles.next_division())
    for (const std::int64_t mother : cycles.due(t)) {
      cycles.remove(mother);
      cycles.add(next_id++, t);
      cycles.add(next_id++, t);
      ++living;
    }
  return living;
}

}  // namespace activesurf
