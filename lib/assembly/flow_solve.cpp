#include "assembly/flow_solve.hpp"

#include <algorithm>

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
                                           SUNContext ctx) {
  const int n = system.size();
  if (static_cast<int>(y_in.size()) != n) throw SolverError("solve_instantaneous_flow: state has the wrong size");
  VectorHandle y(n, ctx), yp(n, ctx), b(n, ctx), z(n, ctx);
  std::copy(y_in.begin(), y_in.end(), y.data());
  for (int c = 0; c < system.num_cells(); ++c)
    if (system.pressure_dof(c) >= 0) y.data()[system.pressure_dof(c)] = 0.0;
  std::fill(yp.data(), yp.data() + n, 0.0);

  // F(X, Xdot, P) = F(X, 0, 0) + A (Xdot, P): solve A z = -F(X, 0, 0).
  system.residual(t, y.data(), yp.data(), b.data());
  for (int i = 0; i < n; ++i) b.data()[i] = -b.data()[i];
  MatrixHandle A(make_sparse_matrix(system.pattern(), ctx));
  system.matrix(t, y.data(), yp.data(), 0.0, 1.0, SUNSparseMatrix_Data(A.m));
  LinearSolverHandle solver(check_created(SUNLinSol_KLU(z.v, A.m, ctx), "SUNLinSol_KLU"));
  check_sundials(SUNLinSolInitialize(solver.s), "SUNLinSolInitialize");
  const int setup = SUNLinSolSetup(solver.s, A.m);
  if (setup != 0)
    throw SolverError("KLU factorisation of the velocity system failed (return code " + std::to_string(setup) +
                      "): the saddle matrix is singular; is friction or viscosity positive?");
  check_sundials(SUNLinSolSolve(solver.s, A.m, z.v, b.v, 0.0), "SUNLinSolSolve");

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
