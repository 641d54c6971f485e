#include "assembly/umfpack_linear_solver.hpp"

#include "assembly/linear_solvers.hpp"

#include <exception>

namespace activesurf {

DofGroups dof_groups(const BlockPattern& blocks) {
  DofGroups g;
  const Layout& layout = blocks.layout();
  for (int c = 0; c < blocks.num_cells(); ++c) {
    for (int a = 0; a < blocks.cell(c).num_vertices(); ++a) g.vertex_first_dof.push_back(layout.offsets[c] + 3 * a);
    if (layout.pressure_dofs[c] >= 0) g.last.push_back(layout.pressure_dofs[c]);
  }
  return g;
}

namespace {

struct UmfpackContent {
  std::shared_ptr<const BlockPattern> blocks;    // of the next setup
  std::shared_ptr<const BlockPattern> analysed;  // of the current ordering and factors
  std::unique_ptr<SparseLU> lu;
  bool factored = false;
  sunindextype last_flag = 0;
};

UmfpackContent* content(SUNLinearSolver S) { return static_cast<UmfpackContent*>(S->content); }

SUNLinearSolver_Type direct_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID custom_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int no_op(SUNLinearSolver) { return SUNLS_SUCCESS; }

int umfpack_setup(SUNLinearSolver S, SUNMatrix A) {
  UmfpackContent* c = content(S);
  try {
    if (SUNSparseMatrix_NNZ(A) < c->blocks->global().nnz() || SUNSparseMatrix_Rows(A) != c->blocks->global().size)
      return c->last_flag = SUNLS_ILL_INPUT;
    if (!c->lu || c->analysed != c->blocks) {
      c->factored = false;
      reanalyse(c->lu, c->blocks->global(), nested_dissection_ordering(c->blocks->global(), dof_groups(*c->blocks)));
    }
    c->analysed = c->blocks;
    const int status = c->lu->factor(SUNSparseMatrix_Data(A));
    c->factored = status == 0;
    return c->last_flag = status == 0 ? SUNLS_SUCCESS : SUNLS_PACKAGE_FAIL_REC;  // singular: IDA cuts the step
  } catch (const std::exception& e) {
    note_linear_solver_failure(e);
    return c->last_flag = SUNLS_PACKAGE_FAIL_UNREC;  // out of memory or a broken pattern
  }
}

int umfpack_solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, realtype) {
  UmfpackContent* c = content(S);
  // No factors (the last setup found the matrix singular): a recoverable failure makes IDA's
  // Newton iteration set up a fresh Jacobian and retry, as SUNDIALS' KLU does.
  if (!c->lu || !c->factored) return c->last_flag = SUNLS_PACKAGE_FAIL_REC;
  try {
    c->lu->solve(N_VGetArrayPointer(b), N_VGetArrayPointer(x));
    return c->last_flag = SUNLS_SUCCESS;
  } catch (const std::exception& e) {
    note_linear_solver_failure(e);
    return c->last_flag = SUNLS_PACKAGE_FAIL_UNREC;
  }
}

sunindextype umfpack_last_flag(SUNLinearSolver S) { return content(S)->last_flag; }

int umfpack_free(SUNLinearSolver S) {
  if (!S) return SUNLS_SUCCESS;
  delete content(S);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver make_umfpack_solver(std::shared_ptr<const BlockPattern> blocks, SUNContext ctx) {
  SUNLinearSolver S = check_created(SUNLinSolNewEmpty(ctx), "SUNLinSolNewEmpty");
  S->ops->gettype = direct_type;
  S->ops->getid = custom_id;
  S->ops->initialize = no_op;
  S->ops->setup = umfpack_setup;
  S->ops->solve = umfpack_solve;
  S->ops->lastflag = umfpack_last_flag;
  S->ops->free = umfpack_free;
  S->content = new UmfpackContent{std::move(blocks), nullptr, nullptr, false, 0};
  return S;
}

void set_umfpack_pattern(SUNLinearSolver S, std::shared_ptr<const BlockPattern> blocks) {
  content(S)->blocks = std::move(blocks);
}

}  // namespace activesurf
