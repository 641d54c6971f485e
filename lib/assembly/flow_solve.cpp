#include "assembly/flow_solve.hpp"

#include <algorithm>
#include <cmath>

namespace activesurf {

SUNMatrix make_sparse_matrix(const SparsePattern& pattern, SUNContext ctx) {
  SUNMatrix A = check_created(SUNSparseMatrix(pattern.size, pattern.size, pattern.nnz(), CSR_MAT, ctx),
                              "SUNSparseMatrix");
  fill_pattern(pattern, A);
  return A;
}

void fill_pattern(const SparsePattern& pattern, SUNMatrix A) {
  std::copy(pattern.row_ptr.begin(), pattern.row_ptr.end(), SUNSparseMatrix_IndexPointers(A));
  std::copy(pattern.cols.begin(), pattern.cols.end(), SUNSparseMatrix_IndexValues(A));
}

InstantaneousFlow solve_instantaneous_flow(const MechanicsSystem& system, double t, const std::vector<double>& y_in,
                                           SUNContext ctx, const LinearSolverOptions& options) {
  const int n = system.size();
  check_state_size(system.layout(), y_in.size(), "solve_instantaneous_flow: the state");
  VectorHandle y(n, ctx), yp(n, ctx), b(n, ctx), z(n, ctx);
  std::copy(y_in.begin(), y_in.end(), y.data());
  for (int c = 0; c < system.num_cells(); ++c)
    if (system.pressure_dof(c) >= 0) y.data()[system.pressure_dof(c)] = 0.0;
  std::fill(yp.data(), yp.data() + n, 0.0);

  // F(X, Xdot, P) = F(X, 0, 0) + A (Xdot, P): solve A z = -F(X, 0, 0).
  system.residual(t, y.data(), yp.data(), b.data());
  for (int i = 0; i < n; ++i) b.data()[i] = -b.data()[i];
  LinearSolverSlot linear(options, ctx);
  linear.update(system, z.v);
  SUNMatrix A = linear.matrix();
  system.matrix(t, y.data(), yp.data(), 0.0, 1.0, SUNSparseMatrix_Data(A));
  check_sundials(SUNLinSolInitialize(linear.solver()), "SUNLinSolInitialize");
  const int setup = SUNLinSolSetup(linear.solver(), A);
  if (setup != 0) {
    // A recoverable failure is a singular matrix; an unrecoverable one says why (memory).
    const std::string why = take_linear_solver_failure();
    throw SolverError("factorisation of the velocity system failed (" + linear_solver_name(linear.kind()) +
                      ", return code " + std::to_string(setup) + "): " +
                      (setup > 0 || why.empty() ? std::string("the saddle matrix is singular; is friction or viscosity "
                                                              "positive?")
                                                : why));
  }
  const double tol = 1e-12 * std::sqrt(N_VDotProd(b.v, b.v));
  N_VConst(0.0, z.v);  // an iterative solver starts from z
  check_sundials(SUNLinSolSolve(linear.solver(), A, z.v, b.v, tol), "SUNLinSolSolve");

  InstantaneousFlow out{std::vector<double>(y_in), std::vector<double>(z.data(), z.data() + n)};
  for (int c = 0; c < system.num_cells(); ++c) {
    const int p = system.pressure_dof(c);
    if (p < 0) continue;
    out.y[p] = out.ydot[p];
    out.ydot[p] = 0.0;
  }
  return out;
}

}  // namespace activesurf
