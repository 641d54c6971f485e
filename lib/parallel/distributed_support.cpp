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
  std::string error;  // this rank's first failure in a callback
};

// Both callbacks communicate (ghost exchanges), so a failure on one rank is agreed by all
// before GMRES goes on: a rank that stopped alone would leave the others waiting.
int flow_times(void* data, N_Vector v, N_Vector z) {
  auto* f = static_cast<FlowSolve*>(data);
  return collective_callback(f->system->comm(), f->error, [&] {
    f->system->multiply(*f->A, nullptr, 0.0, N_VGetArrayPointer(v), N_VGetArrayPointer(z));
    return true;
  });
}

int flow_preconditioner(void* data, N_Vector r, N_Vector z, double, int) {
  auto* f = static_cast<FlowSolve*>(data);
  return collective_callback(f->system->comm(), f->error, [&] {
    f->blocks->solve(N_VGetArrayPointer(r), N_VGetArrayPointer(z));
    return true;
  });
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
  FlowSolve data{&system, &A, &blocks, {}};
  // Three collective steps, each agreed before the next (the factorisation of overlapping
  // blocks exchanges rows, so no rank may enter it while another failed in the assembly).
  const bool assembled = collective_callback(system.comm(), data.error, [&] {
    system.residual(t, y.data(), zero.data(), N_VGetArrayPointer(b));
    N_VScale(-1.0, b, b);
    system.matrix(t, y.data(), zero.data(), 0.0, 1.0, A);
    return true;
  }) == 0;
  // -1: the factorisation threw somewhere (a preconditioner's set-up error, e.g. PETSc's
  // options); 1: it returned false (a singular block).
  const int factor_verdict =
      assembled ? collective_callback(system.comm(), data.error, [&] { return blocks.factor(system, A); }) : 1;
  const bool factored = factor_verdict == 0;
  SUNLinearSolver ls = SUNLinSol_SPGMR(b, SUN_PREC_RIGHT, krylov.krylov_dimension, ctx);
  // Created on every rank or on none: SPGMR allocates locally, and a rank without it must not
  // leave the others in the solve's reductions.
  const bool created = !failed_on_any_rank(system.comm(), ls != nullptr);
  int status = -1;
  if (created && factored) {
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
  if (status != 0) {
    const std::string here = data.error.empty() ? "" : " (on this rank: " + data.error + ")";
    if (!assembled) throw SolverError("the instantaneous flow: the assembly failed on a rank" + here);
    if (!factored && factor_verdict < 0) throw SolverError("the instantaneous flow: the preconditioner failed on a rank" + here);
    if (!factored) throw SolverError("the instantaneous flow: a velocity block is singular on a rank" + here);
    if (!created) throw SolverError("the instantaneous flow: SUNLinSol_SPGMR could not be created on a rank");
    throw SolverError("the instantaneous flow (GMRES with the velocity blocks) failed with return code " +
                      std::to_string(status) + here);
  }
}

}  // namespace activesurf
