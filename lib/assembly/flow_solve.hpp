#pragma once
#include <vector>

#include "assembly/linear_solvers.hpp"
#include "assembly/mechanics_system.hpp"
#include "assembly/sundials_support.hpp"

namespace activesurf {

// A sparse CSR SUNMatrix with the system's pattern (index arrays filled).
SUNMatrix make_sparse_matrix(const SparsePattern& pattern, SUNContext ctx);
// Re-copies the pattern's index arrays (IDA zeroes them before every Jacobian call).
void fill_pattern(const SparsePattern& pattern, SUNMatrix A);

// The instantaneous flow of a configuration: given the control positions in y (pressure
// entries are ignored), the velocities Xdot and constrained pressures P that solve
// F(X, Xdot, P) = 0. F is linear in (Xdot, P), so this is one sparse solve with the saddle
// matrix [[M(X), -grad V], [grad V^T, 0]] with the linear solver of the options (a Krylov
// solver to a relative residual of 1e-12). It is also the consistent initial condition of the DAE.
struct InstantaneousFlow {
  std::vector<double> y;     // the input positions with the solved pressures
  std::vector<double> ydot;  // the solved velocities (zero in the pressure entries)
};

InstantaneousFlow solve_instantaneous_flow(const MechanicsSystem& system, double t, const std::vector<double>& y,
                                           SUNContext ctx, const LinearSolverOptions& options = {});

}  // namespace activesurf
