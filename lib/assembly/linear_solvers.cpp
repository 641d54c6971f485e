#include "assembly/linear_solvers.hpp"

#include <new>
#include <utility>

#include <stdexcept>

#include "assembly/flow_solve.hpp"
#include "assembly/umfpack_linear_solver.hpp"

namespace activesurf {

LinearSolverKind parse_linear_solver(const std::string& name) {
  if (name == "auto") return LinearSolverKind::automatic;
  if (name == "klu") return LinearSolverKind::klu;
  if (name == "umfpack") return LinearSolverKind::umfpack;
  if (name == "krylov") return LinearSolverKind::krylov;
  throw std::invalid_argument("expected 'auto', 'klu', 'umfpack' or 'krylov', got '" + name + "'");
}

std::string linear_solver_name(LinearSolverKind kind) {
  switch (kind) {
    case LinearSolverKind::automatic: return "auto";
    case LinearSolverKind::klu: return "klu";
    case LinearSolverKind::umfpack: return "umfpack";
    case LinearSolverKind::krylov: return "krylov";
  }
  return "?";
}

OwnedBlocks parse_owned_blocks(const std::string& name) {
  if (name == "rank") return OwnedBlocks::rank;
  if (name == "cells") return OwnedBlocks::cells;
  if (name == "overlap") return OwnedBlocks::overlap;
  if (name == "petsc") return OwnedBlocks::petsc;
  throw std::invalid_argument("expected 'rank', 'cells', 'overlap' or 'petsc', got '" + name + "'");
}

std::string owned_blocks_name(OwnedBlocks kind) {
  switch (kind) {
    case OwnedBlocks::rank: return "rank";
    case OwnedBlocks::cells: return "cells";
    case OwnedBlocks::overlap: return "overlap";
    case OwnedBlocks::petsc: return "petsc";
  }
  return "?";
}

LinearSolverKind resolve_linear_solver(const LinearSolverOptions& options, int unknowns) {
  if (options.kind != LinearSolverKind::automatic) return options.kind;
  return unknowns < options.auto_threshold ? LinearSolverKind::klu : LinearSolverKind::umfpack;
}

SUNLinearSolver make_linear_solver(const LinearSolverOptions& options, std::shared_ptr<const BlockPattern> blocks,
                                   N_Vector y_template, SUNMatrix A, SUNContext ctx) {
  switch (resolve_linear_solver(options, blocks->global().size)) {
    case LinearSolverKind::klu: return check_created(SUNLinSol_KLU(y_template, A, ctx), "SUNLinSol_KLU");
    case LinearSolverKind::umfpack: return make_umfpack_solver(std::move(blocks), ctx);
    case LinearSolverKind::krylov:
      return make_block_krylov_solver(std::move(blocks), y_template, options.krylov_dimension, options.krylov_restarts,
                                      options.krylov_overlap, ctx);
    case LinearSolverKind::automatic: break;
  }
  throw std::logic_error("make_linear_solver: unresolved kind");
}

bool LinearSolverSlot::update(const MechanicsSystem& system, N_Vector y_template) {
  if (solver_.s && layout_epoch_ == system.layout_epoch()) return false;  // contacts: prepare_jacobian
  if (N_VGetLength(y_template) != system.size())
    throw SolverError("linear solver: the state vector has " + std::to_string(N_VGetLength(y_template)) +
                      " entries, the system " + std::to_string(system.size()));
  layout_epoch_ = system.layout_epoch();
  pattern_version_ = system.pattern_version();
  blocks_ = system.block_pattern();
  kind_ = resolve_linear_solver(options_, system.size());
  solver_ = LinearSolverHandle();
  matrix_ = MatrixHandle(make_sparse_matrix(system.pattern(), ctx_));
  solver_ = LinearSolverHandle(make_linear_solver(options_, blocks_, y_template, matrix_.m, ctx_));
  check_sundials(SUNLinSolInitialize(solver_.s), "SUNLinSolInitialize");
  return true;
}

void LinearSolverSlot::prepare_jacobian(const MechanicsSystem& system, SUNMatrix J) {
  if (J != matrix_.m) throw SolverError("linear solver: the Jacobian is not the slot's matrix");
  if (layout_epoch_ != system.layout_epoch())
    throw SolverError("linear solver: the system's cells changed since the matrix was made");
  const SparsePattern& pattern = system.pattern();
  if (pattern_version_ != system.pattern_version()) {
    pattern_version_ = system.pattern_version();
    blocks_ = system.block_pattern();
    if (SUNSparseMatrix_NNZ(J) != pattern.nnz())
      check_sundials(SUNSparseMatrix_Reallocate(J, pattern.nnz()), "SUNSparseMatrix_Reallocate");
    // The next setup analyses the new structure (its ordering and symbolic factorisation).
    switch (kind_) {
      case LinearSolverKind::klu:
        check_sundials(SUNLinSol_KLUReInit(solver_.s, J, pattern.nnz(), SUNKLU_REINIT_PARTIAL), "SUNLinSol_KLUReInit");
        break;
      case LinearSolverKind::umfpack: set_umfpack_pattern(solver_.s, blocks_); break;
      case LinearSolverKind::krylov: set_block_krylov_pattern(solver_.s, blocks_); break;
      case LinearSolverKind::automatic: throw std::logic_error("LinearSolverSlot: unresolved kind");
    }
  }
  fill_pattern(pattern, J);  // IDA and KINSOL may zero the index arrays before each call
}

namespace {
thread_local std::string linear_solver_failure;
}

void note_linear_solver_failure(const std::exception& e) {
  linear_solver_failure = dynamic_cast<const std::bad_alloc*>(&e) ? std::string("out of memory") : std::string(e.what());
}

std::string take_linear_solver_failure() { return std::exchange(linear_solver_failure, std::string()); }

}  // namespace activesurf
