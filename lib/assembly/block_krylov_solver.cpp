#include <sunlinsol/sunlinsol_spgmr.h>

#include <exception>

#include "assembly/cell_block_factors.hpp"
#include "assembly/overlapping_blocks.hpp"
#include "assembly/umfpack_linear_solver.hpp"
#include "assembly/linear_solvers.hpp"

namespace activesurf {
namespace {

// GMRES on the global matrix, right preconditioned by the block-diagonal of the cells (each
// cell's block, its rows and columns: positions and pressure, read from the matrix at every
// setup and factorised on its own), or with overlap > 0 by restricted additive Schwarz over
// the cells (OverlappingCellBlocks). With one cell, or cells out of contact, either is the
// exact inverse and GMRES stops after one iteration; block Jacobi leaves the adhesion
// couplings to GMRES, the overlap takes in the neighbours' contact faces.
struct BlockKrylovContent {
  std::shared_ptr<const BlockPattern> blocks;
  CellBlockFactors factors;
  std::unique_ptr<OverlappingCellBlocks> overlapping;  // overlap > 0
  SUNLinearSolver gmres = nullptr;
  SUNMatrix A = nullptr;  // the matrix of the current solve
  bool factored = false;
  sunindextype last_flag = 0;
};

BlockKrylovContent* content(SUNLinearSolver S) { return static_cast<BlockKrylovContent*>(S->content); }

SUNLinearSolver_Type matrix_iterative_type(SUNLinearSolver) { return SUNLINEARSOLVER_MATRIX_ITERATIVE; }
SUNLinearSolver_ID custom_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }

int block_initialize(SUNLinearSolver S) { return SUNLinSolInitialize(content(S)->gmres); }

int matrix_times(void* data, N_Vector v, N_Vector z) {
  auto* c = static_cast<BlockKrylovContent*>(data);
  return SUNMatMatvec(c->A, v, z) == 0 ? 0 : -1;
}

int block_solve_preconditioner(void* data, N_Vector r, N_Vector z, realtype, int) {
  auto* c = static_cast<BlockKrylovContent*>(data);
  try {
    if (c->overlapping) c->overlapping->solve(N_VGetArrayPointer(r), N_VGetArrayPointer(z));
    else c->factors.solve(N_VGetArrayPointer(r), N_VGetArrayPointer(z));
  } catch (const std::exception& e) {
    note_linear_solver_failure(e);
    return -1;
  }
  return 0;
}

int block_setup(SUNLinearSolver S, SUNMatrix A) {
  BlockKrylovContent* c = content(S);
  c->factored = false;
  try {
    const BlockPattern& b = *c->blocks;
    if (SUNSparseMatrix_Rows(A) != b.global().size) return c->last_flag = SUNLS_ILL_INPUT;
    const bool ok = c->overlapping ? c->overlapping->factor(c->blocks, SUNSparseMatrix_Data(A))
                                   : c->factors.factor(c->blocks, b.num_cells(), SUNSparseMatrix_Data(A));
    if (!ok) return c->last_flag = SUNLS_PACKAGE_FAIL_REC;
    c->factored = true;
    return c->last_flag = SUNLS_SUCCESS;
  } catch (const std::exception& e) {
    note_linear_solver_failure(e);
    return c->last_flag = SUNLS_PACKAGE_FAIL_UNREC;
  }
}

int block_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype tol) {
  BlockKrylovContent* c = content(S);
  if (!c->factored) return c->last_flag = SUNLS_PACKAGE_FAIL_REC;  // a failed setup: see umfpack_solve
  c->A = A;
  const int status = SUNLinSolSolve(c->gmres, A, x, b, tol);
  c->last_flag = SUNLinSolLastFlag(c->gmres);
  return status;
}

int block_scaling(SUNLinearSolver S, N_Vector s1, N_Vector s2) { return SUNLinSolSetScalingVectors(content(S)->gmres, s1, s2); }
int block_zero_guess(SUNLinearSolver S, booleantype onoff) { return SUNLinSolSetZeroGuess(content(S)->gmres, onoff); }
int block_iterations(SUNLinearSolver S) { return SUNLinSolNumIters(content(S)->gmres); }
realtype block_residual_norm(SUNLinearSolver S) { return SUNLinSolResNorm(content(S)->gmres); }
N_Vector block_residual(SUNLinearSolver S) { return SUNLinSolResid(content(S)->gmres); }
sunindextype block_last_flag(SUNLinearSolver S) { return content(S)->last_flag; }

int block_free(SUNLinearSolver S) {
  if (!S) return SUNLS_SUCCESS;
  if (BlockKrylovContent* c = content(S)) {
    if (c->gmres) SUNLinSolFree(c->gmres);
    delete c;
  }
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver make_block_krylov_solver(std::shared_ptr<const BlockPattern> blocks, N_Vector y_template,
                                         int krylov_dimension, int restarts, int overlap, SUNContext ctx) {
  auto c = std::make_unique<BlockKrylovContent>();
  c->blocks = std::move(blocks);
  if (overlap > 0) c->overlapping = std::make_unique<OverlappingCellBlocks>(overlap);
  c->gmres = check_created(SUNLinSol_SPGMR(y_template, SUN_PREC_RIGHT, krylov_dimension, ctx), "SUNLinSol_SPGMR");
  check_sundials(SUNLinSol_SPGMRSetMaxRestarts(c->gmres, restarts), "SUNLinSol_SPGMRSetMaxRestarts");
  check_sundials(SUNLinSolSetATimes(c->gmres, c.get(), matrix_times), "SUNLinSolSetATimes");
  check_sundials(SUNLinSolSetPreconditioner(c->gmres, c.get(), nullptr, block_solve_preconditioner),
                 "SUNLinSolSetPreconditioner");
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (!S) {
    SUNLinSolFree(c->gmres);
    throw SolverError("SUNLinSolNewEmpty returned NULL (out of memory)");
  }
  S->ops->gettype = matrix_iterative_type;
  S->ops->getid = custom_id;
  S->ops->initialize = block_initialize;
  S->ops->setup = block_setup;
  S->ops->solve = block_solve;
  S->ops->setscalingvectors = block_scaling;
  S->ops->setzeroguess = block_zero_guess;
  S->ops->numiters = block_iterations;
  S->ops->resnorm = block_residual_norm;
  S->ops->resid = block_residual;
  S->ops->lastflag = block_last_flag;
  S->ops->free = block_free;
  S->content = c.release();
  return S;
}

void set_block_krylov_pattern(SUNLinearSolver S, std::shared_ptr<const BlockPattern> blocks) {
  content(S)->blocks = std::move(blocks);
}

}  // namespace activesurf
