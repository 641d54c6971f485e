#pragma once
#include <optional>
#include <string>
#include <vector>

#include "assembly/layout.hpp"

namespace activesurf {

// What a run reports of each living cell at one output time, as the observable-rate rest
// criterion (time.equilibrium_rate) compares it between consecutive frames: the pressure,
// the limit surface's area and its contact area (the part adhering to other cells).
struct RestObservables {
  double time = 0;
  std::vector<CellId> ids;
  std::vector<double> pressure, area, contact_area;
};

// The fastest relative change per unit time of any observable from `before` to `after`:
// |dP| / (dt max|P|), |dA| / (dt max A) and |dA_c| / (dt max A) (the contact area relative to
// the cell's area, since it may be zero), with `what` naming the observable and the cell.
// Empty when the two cannot be compared: other cells (a division in between) or no time.
struct ObservableRate {
  double rate = 0;
  std::string what;
};
std::optional<ObservableRate> fastest_relative_rate(const RestObservables& before, const RestObservables& after);

}  // namespace activesurf
