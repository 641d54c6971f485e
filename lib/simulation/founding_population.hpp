#pragma once
#include "events/cell_population.hpp"
#include "simulation/scenario.hpp"

namespace activesurf {

// A scenario's cells as the population a run starts from: its system and state
// (build_system), and the founders' lineage (each its own founder, born at t = 0 with its
// initial volume).
CellPopulation founding_population(const Scenario& scenario);

}  // namespace activesurf
