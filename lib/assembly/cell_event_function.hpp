#pragma once
#include <functional>

namespace activesurf {

class MechanicsSystem;

// An event function of the cells: bound - max over cells c of measure(c, x_c), where x_c
// points to cell c's unknowns (positions, then pressure) and c is her index in the system;
// +infinity without cells. Every event of a run has this form (a worst mesh quality, a worst
// aspect ratio, the largest motion since the contact search), which is what lets a
// distributed run evaluate it on each rank's own cells with one reduction instead of
// gathering the whole state.
struct CellEventFunction {
  double bound = 0;
  std::function<double(int cell, const double* x)> measure;
};

// A function of a whole state y (laid out as a MechanicsSystem).
using StateFunction = std::function<double(const double* y)>;

// f as a function of the whole state of `system` (which must outlive it).
StateFunction on_whole_state(const MechanicsSystem& system, CellEventFunction f);

}  // namespace activesurf
