// Distributed cells (docs/performance.md): the pieces of a Newton iteration on a scenario's
// initial state, per rank count. Run under mpirun: mpirun -np N bench_distributed SCENARIO.yaml
// [key.path=value ...]. Prints, as the slowest rank's time (a fixed number of calls, ranks
// synchronised; collective calls cannot be timed by a time budget): one residual, one
// preconditioner setup (the two Jacobian parts assembled + each owned cell's block
// factorised), one Jacobian product, one preconditioner solve, and one GMRES solve of IDA's
// Newton system at c_j = 10 to three tolerances (its iterations); one evaluation of the run's
// event functions, gathered or on the rank's own cells; and per rank the cells, the
// ghosts and the doubles each exchange receives. OWNED_BLOCKS=rank (exported to the ranks:
// mpirun -x OWNED_BLOCKS) preconditions with each rank's whole block instead of the cells'.
#include <mpi.h>
#include <nvector/nvector_parallel.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include <cmath>
#include <limits>
#include <cstdlib>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "assembly/overlapping_blocks.hpp"
#include "events/cell_population.hpp"
#include "geometry/remesh.hpp"
#include "mesh/mesh_quality.hpp"
#include "parallel/owned_preconditioner.hpp"
#include "bench_mpi.hpp"
#include "bench_timing.hpp"
#include "parallel/distributed_system.hpp"
#include "simulation/scenario.hpp"

using namespace activesurf;

namespace {

struct Newton {
  DistributedSystem* d;
  std::vector<double> dy, dydot;
  double cj;
  OwnedPreconditioner blocks;
  std::unique_ptr<OverlappingCellBlocks> overlapping;  // one rank only: OWNED_BLOCKS=overlap2, neighbours
  bool factored = true;  // on every rank, at the last factorisation
  void factor(const std::vector<double>& J) {
    const bool ok = overlapping ? overlapping->factor(d->local().block_pattern(), J.data()) : blocks.factor(*d, J);
    int failed = ok ? 0 : 1;
    MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    factored = failed == 0;
  }
  void solve(const double* r, double* z) const {
    if (overlapping) overlapping->solve(r, z);
    else blocks.solve(r, z);
  }
};

int times(void* data, N_Vector v, N_Vector z) {
  auto* n = static_cast<Newton*>(data);
  n->d->multiply(n->dy, &n->dydot, n->cj, N_VGetArrayPointer(v), N_VGetArrayPointer(z));
  return 0;
}

int precondition(void* data, N_Vector r, N_Vector z, double, int) {
  static_cast<Newton*>(data)->solve(N_VGetArrayPointer(r), N_VGetArrayPointer(z));
  return 0;
}

// Mean seconds of `calls` calls of f on the slowest rank.
template <typename F>
double timed(int calls, F&& f) {
  MPI_Barrier(MPI_COMM_WORLD);
  const auto t0 = bench::Clock::now();
  for (int k = 0; k < calls; ++k) f();
  double t = bench::seconds_since(t0) / calls;
  MPI_Allreduce(MPI_IN_PLACE, &t, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return t;
}

}  // namespace

int run(int argc, char** argv, int rank, int ranks) {
  const Scenario scenario = read_scenario(argv[1], std::vector<std::string>(argv + 2, argv + argc));
  BuiltSystem built = build_system(scenario);
  MechanicsSystem& s = *built.system;
  s.update_contacts(built.y0.data(), true);
  std::unique_ptr<DistributedSystem> distributed = distribute_cells(MPI_COMM_WORLD, s);
  DistributedSystem& d = *distributed;
  const std::vector<double> y = owned_part(s, d, built.y0.data());
  const std::vector<double> yp(y.size(), 0.01);
  d.update_contacts(y.data(), true);

  // OWNED_BLOCKS: rank, cells, overlap (the distributed preconditioners, any number of ranks),
  // or, on one rank, the serial OverlappingCellBlocks variants overlap2 and neighbours.
  const std::string blocks_kind = std::getenv("OWNED_BLOCKS") ? std::getenv("OWNED_BLOCKS") : "cells";
  const bool serial_variant = blocks_kind == "overlap2" || blocks_kind == "neighbours";
  // BENCH_CJ: IDA's c_j (1 / step, about) of the Newton matrix dF/dy + c_j dF/dydot; 10 by default.
  const double cj = std::getenv("BENCH_CJ") ? std::stod(std::getenv("BENCH_CJ")) : 10.0;
  // petsc: the product's default options, then PETSC_OPTIONS (exported: mpirun -x PETSC_OPTIONS).
  Newton n{&d, {}, {}, cj,
           OwnedPreconditioner(serial_variant ? OwnedBlocks::cells : parse_owned_blocks(blocks_kind),
                               LinearSolverOptions{}.petsc_options),
           nullptr};
  if (serial_variant) {
    if (ranks != 1) throw std::runtime_error("OWNED_BLOCKS=" + blocks_kind + " is serial: run on one rank");
    n.overlapping = blocks_kind == "neighbours" ? std::make_unique<OverlappingCellBlocks>(1, true)
                                                : std::make_unique<OverlappingCellBlocks>(2);
  }
  const int owned_cells = static_cast<int>(d.owned_cells().size());
  std::vector<double> F(d.owned_size()), w(d.owned_size());
  const double t_res = timed(5, [&] { d.residual(0.0, y.data(), yp.data(), F.data()); });
  const double t_setup = timed(2, [&] {
    d.matrix(0.0, y.data(), yp.data(), 1.0, 0.0, n.dy);
    d.matrix(0.0, y.data(), yp.data(), 0.0, 1.0, n.dydot);
    std::vector<double> J(n.dy.size());
    for (std::size_t e = 0; e < J.size(); ++e) J[e] = n.dy[e] + n.cj * n.dydot[e];
    n.factor(J);
  });
  const double t_mult = timed(10, [&] { d.multiply(n.dy, &n.dydot, n.cj, F.data(), w.data()); });
  const double t_prec = timed(10, [&] { n.solve(F.data(), w.data()); });
  // The contact search, forced (every element pair searched, the same pairs found): the whole
  // system's, which the replicated run loop repeats on every rank at a stop that rebuilds it,
  // and the rank's own cells against her ghosts.
  const double t_whole_search = timed(2, [&] { s.update_contacts(built.y0.data(), true); });
  const double t_own_search = timed(2, [&] { d.update_contacts(y.data(), true); });

  SUNContext ctx = nullptr;
  MPI_Comm comm = MPI_COMM_WORLD;
  SUNContext_Create(&comm, &ctx);
  N_Vector b = N_VNew_Parallel(comm, d.owned_size(), d.global_size(), ctx), x = N_VClone(b), scale = N_VClone(b);
  std::copy(F.begin(), F.end(), N_VGetArrayPointer(b));
  for (int i = 0; i < d.owned_size(); ++i) N_VGetArrayPointer(scale)[i] = 1.0 / (1e-4 * std::abs(y[i]) + 1e-6);
  SUNLinearSolver ls = SUNLinSol_SPGMR(b, SUN_PREC_RIGHT, 20, ctx);
  SUNLinSol_SPGMRSetMaxRestarts(ls, 5);
  SUNLinSolSetATimes(ls, &n, times);
  SUNLinSolSetPreconditioner(ls, &n, nullptr, precondition);
  SUNLinSolSetScalingVectors(ls, scale, scale);
  SUNLinSolInitialize(ls);
  // IDA asks GMRES for a scaled (WRMS-weighted) residual below 0.05 x its Newton tolerance
  // 0.33; Newton's right-hand sides are the residuals at predicted states, O(1) in that norm,
  // so a solve must reduce the residual by ~1e-2. Here b = F at the initial state, far from
  // rest: the iterations for reductions by 1e-2, 1e-4 and 1e-6 of its scaled norm.
  N_Vector sb = N_VClone(b);
  N_VProd(scale, b, sb);
  const double b_norm = std::sqrt(N_VDotProd(sb, sb));
  N_VDestroy(sb);
  int iterations[3] = {0, 0, 0};
  double t_solve[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k)
    t_solve[k] = timed(1, [&] {
      N_VConst(0.0, x);
      SUNLinSolSolve(ls, nullptr, x, b, b_norm * std::pow(1e-2, k + 1));
      iterations[k] = SUNLinSolNumIters(ls);
    });

  // The run's event functions (worst mesh quality, worst aspect ratio, largest motion since
  // the contact search), one evaluation of all three: as the replicated run loop did (the
  // whole state gathered, every cell evaluated on every rank), and as it does now (own
  // cells, one reduction per function).
  const std::vector<CellEventFunction> events = {
      {1.0, cell_measure(&s, [](const TriangleMesh& mesh, const auto& X) { return mesh_quality(mesh, X).max_I; })},
      {1.0, cell_measure(&s, [](const TriangleMesh& mesh, const auto& X) { return worst_aspect_ratio(mesh, X); })},
      s.contact_event_function()};
  std::vector<int> counts(ranks), offsets(ranks, 0);
  const int owned_size = d.owned_size();
  MPI_Allgather(&owned_size, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  for (int r = 1; r < ranks; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<double> whole(s.size());
  volatile double sink = 0;  // keeps the evaluations from being optimised away
  const double t_events_gathered = timed(10, [&] {
    MPI_Allgatherv(y.data(), owned_size, MPI_DOUBLE, whole.data(), counts.data(), offsets.data(), MPI_DOUBLE,
                   MPI_COMM_WORLD);
    for (const CellEventFunction& f : events) sink = sink + on_whole_state(s, f)(built.y0.data());
  });
  const double t_events_owned = timed(10, [&] {
    for (const CellEventFunction& f : events) sink = sink + on_owned_cells(d, f, y.data());
  });

  int ghost_dofs = 0;
  for (int c : d.ghost_cells()) ghost_dofs += s.cell(c).num_dofs();
  // Element pairs a rank evaluates: those of its owned cells, a pair across two ranks on both.
  int cut_pairs = 0;
  const int owned = static_cast<int>(d.owned_cells().size());
  for (const ElementPair& p : d.local().contacts()) cut_pairs += (p.cell_i < owned) != (p.cell_j < owned) ? 1 : 0;
  std::vector<int> row = {owned_cells, static_cast<int>(d.ghost_cells().size()), d.owned_size(), ghost_dofs,
                          static_cast<int>(d.local().contacts().size()), cut_pairs};
  std::vector<int> rows(6 * ranks);
  MPI_Gather(row.data(), 6, MPI_INT, rows.data(), 6, MPI_INT, 0, MPI_COMM_WORLD);
  // BENCH_DESCRIBE: print the preconditioner (PETSc's PCView; collective).
  const std::string description = std::getenv("BENCH_DESCRIBE") ? n.blocks.describe() : "";
  if (rank == 0) {
    std::printf("%s: %d cells, %ld unknowns, %d ranks\n", argv[1], s.num_cells(), d.global_size(), ranks);
    std::printf("preconditioner: %s blocks, c_j = %g%s\n", blocks_kind.c_str(), cj,
                n.factored ? "" : " (THE FACTORISATION FAILED on some rank: the figures below are meaningless)");
    if (!description.empty()) std::printf("%s\n", description.c_str());
    std::printf("seconds (slowest rank): residual %.4f, setup (2 assemblies + block factors) %.4f, J v %.5f, "
                "preconditioner solve %.5f\n", t_res, t_setup, t_mult, t_prec);
    std::printf("contact search (forced): the whole system %.4f s, each rank's own cells against her ghosts %.4f s\n",
                t_whole_search, t_own_search);
    std::printf("GMRES to 1e-2 / 1e-4 / 1e-6 of the scaled residual: %.4f / %.4f / %.4f s (%d / %d / %d iterations; "
                "at most 120)\n", t_solve[0], t_solve[1], t_solve[2], iterations[0], iterations[1], iterations[2]);
    std::printf("event functions (3), one evaluation: %.5f s gathered and over every cell, %.5f s over own cells "
                "and reduced\n", t_events_gathered, t_events_owned);
    for (int r = 0; r < ranks; ++r)
      std::printf("rank %d: %d cells, %d ghosts, %d owned unknowns, %d doubles received per exchange, %d element "
                  "pairs evaluated (%d of them cut; the whole system: %zu)\n", r, rows[6 * r], rows[6 * r + 1],
                  rows[6 * r + 2], rows[6 * r + 3], rows[6 * r + 4], rows[6 * r + 5], s.contacts().size());
  }
  SUNLinSolFree(ls);
  N_VDestroy(b);
  N_VDestroy(x);
  N_VDestroy(scale);
  SUNContext_Free(&ctx);
  return 0;
}

int main(int argc, char** argv) {
  return bench::run_under_mpi(argc, argv, "bench_distributed", "bench_distributed SCENARIO.yaml [key.path=value ...]", 2,
                              std::numeric_limits<int>::max(), [&](int rank, int ranks) { return run(argc, argv, rank, ranks); });
}
