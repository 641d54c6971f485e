// The events' per-cell work on 1 or more ranks: each cell's owner computes her
// reparametrisation, remesh and division (OwnersCompute), the cells dealt round robin.
//   mpirun -np N bench_distributed_events SCENARIO.yaml [REPARAMETRISATION_ITERATIONS]
// Prints, per event, the slowest rank's wall time for one application to every cell of the
// scenario (remeshing with threshold 1 so that every cell is due, reparametrisation by period,
// division of every cell by a random plane; the reparametrisation's pseudo-steps capped at
// REPARAMETRISATION_ITERATIONS, default the scenario's 100). Prints figures, asserts nothing.
#include <mpi.h>

#include <cstdio>
#include <cstdlib>

#include "bench_mpi.hpp"
#include "bench_timing.hpp"
#include "events/division_event.hpp"
#include "events/remeshing_event.hpp"
#include "events/reparametrisation_event.hpp"
#include "simulation/founding_population.hpp"
#include "simulation/owners_compute.hpp"

using namespace activesurf;

namespace {

// The scenario's cells, dealt round robin over the ranks.
CellPopulation population(const Scenario& s, int ranks) {
  CellPopulation cells = founding_population(s);
  std::map<CellId, int> owners;
  for (int c = 0; c < cells.system->num_cells(); ++c) owners[cells.system->cell_id(c)] = c % ranks;
  cells.work = std::make_shared<OwnersCompute>(MPI_COMM_WORLD, owners);
  return cells;
}

// The slowest rank's time of f.
template <class F>
double slowest(F&& f) {
  MPI_Barrier(MPI_COMM_WORLD);
  const auto t0 = bench::Clock::now();
  f();
  double t = bench::seconds_since(t0);
  MPI_Allreduce(MPI_IN_PLACE, &t, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return t;
}

int run(int argc, char** argv, int rank, int ranks) {
  Scenario s = read_scenario(argv[1]);
  s.growth.cycle_time = 2.0;  // every cell due at once: its cycle time has no spread
  s.growth.spread = 0;
  s.growth.longest_axis = false;
  s.growth.plane.reset();
  CellPopulation cells = population(s, ranks);
  const int n = cells.system->num_cells();
  // Twice: the first includes what a process builds once (the founders' template cells).
  const double first_remesh = slowest([&] { RemeshingEvent(1.0, true).apply(1.0, cells); });
  cells.remeshed_aspect.clear();  // so that every cell is due again
  const double remesh = slowest([&] { RemeshingEvent(1.0, true).apply(1.0, cells); });
  ReparametrisationOptions options;
  if (argc == 3) options.max_iterations = std::atoi(argv[2]);
  const double reparametrise = slowest([&] { ReparametrisationEvent(0, 0.5, options).apply(0.5, cells); });
  DivisionEvent division(s.growth);
  const double t = division.next_stop(cells);
  const double divide = slowest([&] { division.apply(t, cells); });
  if (rank == 0)
    std::printf("%d ranks, %d cells: remeshing %.2f s (the first time %.2f s), reparametrisation %.2f s, division %.2f s "
                "(%d cells after)\n",
                ranks, n, remesh, first_remesh, reparametrise, divide, cells.system->num_cells());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return bench::run_under_mpi(argc, argv, "bench_distributed_events",
                              "mpirun -np N bench_distributed_events SCENARIO.yaml [REPARAMETRISATION_ITERATIONS]", 2, 3,
                              [&](int rank, int ranks) { return run(argc, argv, rank, ranks); });
}
