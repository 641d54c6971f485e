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
  if (solver_.s && pattern_version_ == system.pattern_version()) return false;
  if (N_VGetLength(y_template) != system.size())
    throw SolverError("linear solver: the state vector has " + std::to_string(N_VGetLength(y_template)) +
                      " entries, the system " + std::to_string(system.size()));
  pattern_version_ = system.pattern_version();
  blocks_ = system.block_pattern();
  kind_ = resolve_linear_solver(options_, system.size());
  solver_ = LinearSolverHandle();
  matrix_ = MatrixHandle(make_sparse_matrix(system.pattern(), ctx_));
  solver_ = LinearSolverHandle(make_linear_solver(options_, blocks_, y_template, matrix_.m, ctx_));
  // IDA and KINSOL initialise a linear solver only at their own (re)initialisation, not when
  // one is swapped in mid-run (a new pattern): do it here, for every kind.
  check_sundials(SUNLinSolInitialize(solver_.s), "SUNLinSolInitialize");
  return true;
}

namespace {
thread_local std::string linear_solver_failure;
}

void note_linear_solver_failure(const std::exception& e) {
  linear_solver_failure = dynamic_cast<const std::bad_alloc*>(&e) ? std::string("out of memory") : std::string(e.what());
}

std::string take_linear_solver_failure() { return std::exchange(linear_solver_failure, std::string()); }

}  // namespace activesurf
