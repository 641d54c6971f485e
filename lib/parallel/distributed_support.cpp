#include "parallel/distributed_support.hpp"

#include <nvector/nvector_parallel.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include <cmath>
#include <exception>
#include <string>

#include "assembly/sundials_support.hpp"  // SolverError, check_created
#include "parallel/mpi_check.hpp"

namespace activesurf {
namespace {

struct FlowSolve {
  DistributedSystem* system;
  const std::vector<double>* A;
  const OwnedPreconditioner* blocks;
};

int flow_times(void* data, N_Vector v, N_Vector z) {
  auto* f = static_cast<FlowSolve*>(data);
  try {
    f->system->multiply(*f->A, nullptr, 0.0, N_VGetArrayPointer(v), N_VGetArrayPointer(z));
    return 0;
  } catch (const std::exception&) {
    return -1;
  }
}

int flow_preconditioner(void* data, N_Vector r, N_Vector z, double, int) {
  auto* f = static_cast<FlowSolve*>(data);
  f->blocks->solve(N_VGetArrayPointer(r), N_VGetArrayPointer(z));
  return 0;
}

}  // namespace

N_Vector new_owned_vector(const DistributedSystem& system, SUNContext ctx) {
  return check_created(N_VNew_Parallel(system.comm(), system.owned_size(), system.global_size(), ctx),
                       "N_VNew_Parallel");
}

bool failed_on_any_rank(MPI_Comm comm, bool ok) {
  int failed = ok ? 0 : 1;
  check_mpi(MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MAX, comm), "MPI_Allreduce (failure verdict)");
  return failed != 0;
}

int collective_callback_code(MPI_Comm comm, bool returned_true, bool threw) {
  int worst = threw ? 2 : returned_true ? 0 : 1;
  check_mpi(MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_INT, MPI_MAX, comm), "MPI_Allreduce (callback verdict)");
  return worst == 2 ? -1 : worst;
}

void distributed_instantaneous_flow(DistributedSystem& system, double t, std::vector<double>& y,
                                    std::vector<double>& yp, OwnedPreconditioner& blocks,
                                    const LinearSolverOptions& krylov, SUNContext ctx) {
  const int n = system.owned_size();
  const std::vector<int> pressures = system.owned_pressure_dofs();
  for (int p : pressures) y[p] = 0.0;
  std::vector<double> zero(n, 0.0), A;
  N_Vector b = new_owned_vector(system, ctx);
  N_Vector z = check_created(N_VClone(b), "N_VClone");
  system.residual(t, y.data(), zero.data(), N_VGetArrayPointer(b));
  N_VScale(-1.0, b, b);
  system.matrix(t, y.data(), zero.data(), 0.0, 1.0, A);
  const bool factored = !failed_on_any_rank(system.comm(), blocks.factor(system, A));
  FlowSolve data{&system, &A, &blocks};
  SUNLinearSolver ls = SUNLinSol_SPGMR(b, SUN_PREC_RIGHT, krylov.krylov_dimension, ctx);
  int status = -1;
  if (ls && factored) {
    // Each set-up call's code checked; the first that fails is the one reported.
    status = SUNLinSol_SPGMRSetMaxRestarts(ls, krylov.krylov_restarts);
    if (status == 0) status = SUNLinSolSetATimes(ls, &data, flow_times);
    if (status == 0) status = SUNLinSolSetPreconditioner(ls, &data, nullptr, flow_preconditioner);
    if (status == 0) status = SUNLinSolInitialize(ls);
    if (status == 0) {
      N_VConst(0.0, z);
      status = SUNLinSolSolve(ls, nullptr, z, b, 1e-12 * std::sqrt(N_VDotProd(b, b)));
    }
  }
  const double* zz = N_VGetArrayPointer(z);
  yp.assign(zz, zz + n);
  for (int p : pressures) {
    y[p] = yp[p];
    yp[p] = 0.0;
  }
  if (ls) SUNLinSolFree(ls);
  N_VDestroy(z);
  N_VDestroy(b);
  if (status != 0)
    throw SolverError(!ls ? std::string("the instantaneous flow: SUNLinSol_SPGMR could not be created")
                          : "the instantaneous flow (GMRES with the cell blocks) failed with return code " +
                                std::to_string(status) + (factored ? "" : ": a cell's velocity block is singular"));
}

}  // namespace activesurf
