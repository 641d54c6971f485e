// Assembly throughput (residual and Jacobian, one core) and KLU factorisation time of the
// single-cell mechanics system on fitted spheres.
// Usage: bench_assembly [min_level max_level [max_factor_level]]
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "assembly/cell_factory.hpp"
#include "assembly/flow_solve.hpp"
#include "bench_cluster.hpp"
#include "bench_timing.hpp"

using namespace activesurf;
using bench::Clock;
using bench::seconds_since;
using bench::time_per_call;

int main(int argc, char** argv) {
  const int lo = argc > 2 ? std::atoi(argv[1]) : 3, hi = argc > 2 ? std::atoi(argv[2]) : 6;
  const int max_factor = argc > 3 ? std::atoi(argv[3]) : 5;
  SundialsContext ctx;
  std::printf("%5s %8s %9s %10s %12s %12s %14s %14s %12s %10s\n", "level", "N_v", "dofs", "nnz", "residual[s]",
              "jacobian[s]", "res qp/s", "jac qp/s", "KLU fact[s]", "solve[s]");
  for (int level = lo; level <= hi; ++level) {
    const SphereCell cell = make_sphere_cell(level, 1.0, Eigen::Vector3d::Zero(), bench::patterned_cell_parameters());
    const MechanicsSystem sys({cell.model});
    const int n = sys.size();
    std::vector<double> y(cell.positions.data(), cell.positions.data() + cell.positions.size());
    y.push_back(1.5);
    std::vector<double> yp(n, 0.01), F(n), values(sys.pattern().nnz());
    const double qp = static_cast<double>(cell.model.table->num_elements()) * cell.model.table->num_points();
    const double t_res = time_per_call([&] { sys.residual(0.0, y.data(), yp.data(), F.data()); });
    const double t_jac = time_per_call([&] { sys.matrix(0.0, y.data(), yp.data(), 1.0, 10.0, values.data()); });
    std::printf("%5d %8d %9d %10ld %12.4f %12.4f %14.3e %14.3e", level, cell.model.num_vertices(), n,
                static_cast<long>(sys.pattern().nnz()), t_res, t_jac, qp / t_res, qp / t_jac);
    if (level <= max_factor) {
      VectorHandle x(n, ctx), b(n, ctx);
      MatrixHandle A(make_sparse_matrix(sys.pattern(), ctx));
      std::copy(values.begin(), values.end(), SUNSparseMatrix_Data(A.m));
      LinearSolverHandle ls(SUNLinSol_KLU(x.v, A.m, ctx));
      SUNLinSolInitialize(ls.s);
      auto t0 = Clock::now();
      check_sundials(SUNLinSolSetup(ls.s, A.m), "SUNLinSolSetup");
      const double t_fact = seconds_since(t0);
      std::fill(b.data(), b.data() + n, 1.0);
      t0 = Clock::now();
      check_sundials(SUNLinSolSolve(ls.s, A.m, x.v, b.v, 0.0), "SUNLinSolSolve");
      std::printf(" %12.3f %10.4f\n", t_fact, seconds_since(t0));
    } else {
      std::printf(" %12s %10s\n", "skipped", "-");
    }
    std::fflush(stdout);
  }
  return 0;
}
