#include "simulation/founding_population.hpp"

namespace activesurf {

CellPopulation founding_population(const Scenario& scenario) {
  BuiltSystem built = build_system(scenario);
  CellPopulation cells(scenario.cells, std::move(built.system), std::move(built.y0), std::move(built.specs),
                       std::move(built.material));
  for (int c = 0; c < cells.system->num_cells(); ++c) {
    const CellId id = cells.system->cell_id(c);
    cells.lineage[id] = CellLineage{-1, 0.0, 0, static_cast<int>(id), cells.system->cell(c).pressure.V0(0)};
  }
  return cells;
}

}  // namespace activesurf
