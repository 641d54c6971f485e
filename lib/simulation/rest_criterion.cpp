#include "simulation/rest_criterion.hpp"

#include <algorithm>
#include <cmath>

namespace activesurf {

std::optional<ObservableRate> fastest_relative_rate(const RestObservables& before, const RestObservables& after) {
  const double dt = after.time - before.time;
  if (!(dt > 0) || before.ids != after.ids) return std::nullopt;
  ObservableRate fastest;
  auto consider = [&](double change, double scale, const char* name, std::size_t c) {
    // A quantity that is zero at both times (an imposed zero pressure) does not change.
    const double rate = change == 0 ? 0 : std::abs(change) / (dt * scale);
    if (rate > fastest.rate || fastest.what.empty())
      fastest = {rate, std::string(name) + " of cell " + std::to_string(after.ids[c])};
  };
  for (std::size_t c = 0; c < after.ids.size(); ++c) {
    const double area = std::max(before.area[c], after.area[c]);
    consider(after.pressure[c] - before.pressure[c], std::max(std::abs(before.pressure[c]), std::abs(after.pressure[c])),
             "pressure", c);
    consider(after.area[c] - before.area[c], area, "area", c);
    consider(after.contact_area[c] - before.contact_area[c], area, "contact area", c);
  }
  return fastest;
}

}  // namespace activesurf
