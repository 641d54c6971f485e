#pragma once
// What both distributed integrators (IDA, the Euler reference) share: parallel vectors of the
// owned unknowns, the collective verdict on a failure, and the consistent start.
#include <sundials/sundials_context.h>
#include <sundials/sundials_nvector.h>

#include <exception>
#include <string>
#include <vector>

#include "assembly/linear_solvers.hpp"
#include "integrators/sundials_messages.hpp"
#include "parallel/distributed_system.hpp"
#include "parallel/owned_preconditioner.hpp"

namespace activesurf {

// The instantaneous flow of distributed cells at (t, X): the rates Xdot and pressures P with
// F(X, Xdot, P) = 0, which F's linearity in (Xdot, P) makes one linear solve
// A (Xdot, P) = -F(X, 0, 0), A = dF/d(Xdot, P). Solved by GMRES (products exchanged like the
// integrators') preconditioned by `blocks` factorised from A — exact per cell, since dF/dXdot
// couples no two cells, so one or two iterations — to 1e-12. y (owned) gets the pressures,
// yp the rates (zero for pressures). The consistent start of both distributed integrators.
// Collective; throws SolverError when GMRES fails or a block is singular on any rank.
void distributed_instantaneous_flow(DistributedSystem& system, double t, std::vector<double>& y,
                                    std::vector<double>& yp, OwnedPreconditioner& blocks,
                                    const LinearSolverOptions& krylov, SUNContext ctx);

// A parallel N_Vector whose local part is this rank's owned vector (length owned_size).
N_Vector new_owned_vector(const DistributedSystem& system, SUNContext ctx);

// True on every rank when `ok` is false on any: the collective verdict of a callback, so the
// ranks never disagree about a failure.
bool failed_on_any_rank(MPI_Comm comm, bool ok);

// The return code of a SUNDIALS callback run on every rank, agreed by all of them in one
// reduction: 0 when `work` returned true everywhere; 1 (recoverable: IDA cuts the step,
// KINSOL's line search backs off) when it returned false on some rank and threw on none;
// -1 (unrecoverable) when it threw on some rank, whose message is kept in `error` there.
int collective_callback_code(MPI_Comm comm, bool returned_true, bool threw);
template <typename Work>
int collective_callback(MPI_Comm comm, std::string& error, Work&& work) {
  bool returned_true = false, threw = false;
  try {
    returned_true = work();
  } catch (const std::exception& e) {
    error = callback_error_text(e);
    threw = true;
  }
  return collective_callback_code(comm, returned_true, threw);
}

}  // namespace activesurf
