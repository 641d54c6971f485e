// Linear solvers behind the factory (docs/performance.md): (1) one cell per mesh level: the
// factorisation (a setup after the first, which also analyses the pattern) and one solve of
// IDA's Jacobian system with each solver; (2) clusters of 2, 8 and 27 adhering cells on a
// cubic lattice: residual, Jacobian and factorisation + solve per cell, with each solver.
// Krylov solves (block Jacobi, and restricted additive Schwarz with 1 and 2 layers of
// overlap: krylov+o1, +o2) use IDA's stopping test (WRMS norm with rtol 1e-6, atol 1e-8
// weights, 0.05 x the Newton tolerance 0.33). The right-hand side is F at the benchmark's
// state, far from any Newton iterate; BENCH_NEWTON_WRMS=w scales it to WRMS norm w (a
// Newton residual's few), BENCH_RESIDUALS=1 prints GMRES's initial and final residuals.
// The last line is issue 20's figure: the linear algebra per cell (one factorisation and one
// solve, over the cells) of 27 adhering cells over that of 2, each with the solver cheapest
// for it.
// Usage: bench_linear_solvers [max_level [max_klu_level [cluster_level cluster_width cluster_subdivisions]]]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <numbers>
#include <string>

#include "assembly/linear_solvers.hpp"
#include "bench_cluster.hpp"
#include "bench_timing.hpp"

using namespace activesurf;
using bench::Clock;
using bench::seconds_since;
using bench::time_per_call;

namespace {

struct SolveTiming {
  double analyse_and_factor = 0, factor = 0, solve = 0;
  int iterations = 0;
};

SolveTiming time_solver(const MechanicsSystem& s, const std::vector<double>& y, const std::vector<double>& yp,
                        LinearSolverKind kind, int overlap = 0) {
  SundialsContext ctx;
  const int n = s.size();
  VectorHandle x(n, ctx), b(n, ctx), w(n, ctx);
  LinearSolverOptions o;
  o.kind = kind;
  o.krylov_overlap = overlap;
  LinearSolverSlot slot(o, ctx);
  slot.update(s, x.v);
  s.matrix(0.0, y.data(), yp.data(), 1.0, 10.0, SUNSparseMatrix_Data(slot.matrix()));
  s.residual(0.0, y.data(), yp.data(), b.data());
  for (int i = 0; i < n; ++i) w.data()[i] = 1.0 / (1e-6 * std::abs(y[i]) + 1e-8);
  if (const char* wrms = std::getenv("BENCH_NEWTON_WRMS")) {
    // The right-hand side of a Newton iteration: IDA's residual there has a WRMS norm of a few
    // (its convergence test is 0.33), not the 1e6 of F at this arbitrary state.
    N_VProd(b.v, w.v, x.v);
    N_VScale(std::atof(wrms) * std::sqrt(double(n)) / std::sqrt(N_VDotProd(x.v, x.v)), b.v, b.v);
  }
  const SUNLinearSolver ls = slot.solver();
  const bool iterative = SUNLinSolGetType(ls) != SUNLINEARSOLVER_DIRECT;
  const double tol = iterative ? std::sqrt(static_cast<double>(n)) * 0.05 * 0.33 : 0.0;
  if (iterative) SUNLinSolSetScalingVectors(ls, w.v, w.v);
  SolveTiming t;
  auto t0 = Clock::now();
  check_sundials(SUNLinSolSetup(ls, slot.matrix()), "SUNLinSolSetup");
  t.analyse_and_factor = seconds_since(t0);
  t.factor = time_per_call([&] { check_sundials(SUNLinSolSetup(ls, slot.matrix()), "SUNLinSolSetup"); }, 0.5);
  t.solve = time_per_call([&] {
    N_VConst(0.0, x.v);
    check_sundials(SUNLinSolSolve(ls, slot.matrix(), x.v, b.v, tol), "SUNLinSolSolve");
  }, 0.3);
  t.iterations = iterative ? SUNLinSolNumIters(ls) : 0;
  if (iterative && std::getenv("BENCH_RESIDUALS")) {
    N_VProd(b.v, w.v, x.v);
    std::printf("  [GMRES: |W b|_2 %.3e -> final residual %.3e, tolerance %.3e]\n", std::sqrt(N_VDotProd(x.v, x.v)),
                SUNLinSolResNorm(ls), tol);
  }
  return t;
}

const LinearSolverKind kinds[] = {LinearSolverKind::klu, LinearSolverKind::umfpack, LinearSolverKind::krylov};

}  // namespace

int main(int argc, char** argv) {
  const int max_level = argc > 1 ? std::atoi(argv[1]) : 5;
  const int max_klu = argc > 2 ? std::atoi(argv[2]) : 4;
  const int cluster_level = argc > 5 ? std::atoi(argv[3]) : 2;
  const double cluster_width = argc > 5 ? std::atof(argv[4]) : 0.1;
  const int cluster_subdivisions = argc > 5 ? std::atoi(argv[5]) : 0;

  std::printf("one cell (tension pattern, bending, friction, volume constrained): IDA's Jacobian, c_j = 10\n");
  std::printf("%5s %8s %10s %8s %12s %12s %10s %6s\n", "level", "dofs", "nnz", "solver", "first[s]", "factor[s]",
              "solve[s]", "iters");
  for (int level = 2; level <= max_level; ++level) {
    const SphereCell cell = make_sphere_cell(level, 1.0, Eigen::Vector3d::Zero(), bench::patterned_cell_parameters());
    const MechanicsSystem sys({cell.model});
    std::vector<double> y(cell.positions.data(), cell.positions.data() + cell.positions.size());
    y.push_back(1.5);
    const std::vector<double> yp(sys.size(), 0.01);
    for (LinearSolverKind k : kinds) {
      if (k == LinearSolverKind::klu && level > max_klu) continue;
      const SolveTiming t = time_solver(sys, y, yp, k);
      std::printf("%5d %8d %10ld %8s %12.4f %12.4f %10.5f %6d\n", level, sys.size(), static_cast<long>(sys.pattern().nnz()),
                  linear_solver_name(k).c_str(), t.analyse_and_factor, t.factor, t.solve, t.iterations);
      std::fflush(stdout);
    }
  }

  std::printf("\nclusters on a cubic lattice at d*, level %d, l~ = %.3g, %d subdivisions: seconds per cell\n",
              cluster_level, cluster_width, cluster_subdivisions);
  // Per cell, and per cell-or-contact: with adhesion the work grows with the contacts too (a
  // cell of the 27-cell cluster has 4 neighbours, one of the doublet 1).
  std::printf("%6s %9s %8s %11s %11s %9s %11s %10s %6s %14s %14s\n", "cells", "contacts", "el.pairs", "residual",
              "jacobian", "solver", "factor", "solve", "iters", "res+jac+f+s", "per cell+cont");
  std::map<int, std::pair<double, std::string>> cheapest;  // cells -> (factor + solve per cell, solver)
  for (int n : {2, 8, 27}) {
    cheapest[n] = {std::numeric_limits<double>::infinity(), ""};
    bench::Cluster c = bench::make_cluster(bench::cubic_lattice(n), cluster_level, cluster_width, cluster_subdivisions);
    MechanicsSystem& s = *c.system;
    s.update_contacts(c.y.data(), true);
    const int contacts = static_cast<int>(s.block_pattern()->couplings().size());
    std::vector<double> F(s.size()), values(s.pattern().nnz());
    const double t_res = time_per_call([&] { s.residual(0, c.y.data(), c.yp.data(), F.data()); }) / n;
    const double t_jac = time_per_call([&] { s.matrix(0, c.y.data(), c.yp.data(), 1.0, 10.0, values.data()); }) / n;
    // Krylov with block Jacobi (overlap 0) and restricted additive Schwarz (overlap 1, 2).
    const std::pair<LinearSolverKind, int> solvers[] = {{LinearSolverKind::klu, 0},    {LinearSolverKind::umfpack, 0},
                                                        {LinearSolverKind::krylov, 0}, {LinearSolverKind::krylov, 1},
                                                        {LinearSolverKind::krylov, 2}};
    for (const auto& [k, overlap] : solvers) {
      if (k == LinearSolverKind::klu && n > 8) continue;  // minutes: KLU fills in across the contacts
      const SolveTiming t = time_solver(s, c.y, c.yp, k, overlap);
      const double per_cell = t_res + t_jac + (t.factor + t.solve) / n;
      const std::string name = linear_solver_name(k) + (overlap > 0 ? "+o" + std::to_string(overlap) : "");
      const double algebra = (t.factor + t.solve) / n;
      if (algebra < cheapest[n].first) cheapest[n] = {algebra, name};
      std::printf("%6d %9d %8zu %11.5f %11.5f %9s %11.5f %10.5f %6d %14.5f %14.5f\n", n, contacts, s.contacts().size(),
                  t_res, t_jac, name.c_str(), t.factor / n, t.solve / n, t.iterations, per_cell,
                  per_cell * n / (n + contacts));
      std::fflush(stdout);
    }
  }
  std::printf("cheapest linear algebra per cell: 2 cells %.5f s (%s), 27 cells %.5f s (%s)\n", cheapest[2].first,
              cheapest[2].second.c_str(), cheapest[27].first, cheapest[27].second.c_str());
  std::printf("linear algebra per cell, 27 cells / 2 cells: %.2f\n", cheapest[27].first / cheapest[2].first);
  return 0;
}
