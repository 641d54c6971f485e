#pragma once
// PETSc's preconditioners on the distributed Newton matrix (OwnedBlocks::petsc): the owned rows
// copied into a PETSc parallel AIJ matrix, any PETSc PC chosen by PETSc's own options (e.g.
// "-pc_type lu -pc_factor_mat_solver_type mumps", "-pc_type gasm -pc_gasm_overlap 1
// -sub_pc_type lu -sub_pc_factor_mat_solver_type umfpack", or "-pc_type fieldsplit" with the
// fields "x" (positions) and "p" (pressures) set here). Built only when PETSc is found
// (otherwise petsc_preconditioner_absent.cpp stands in); measured against our own
// preconditioners in docs/performance.md.
#include <memory>
#include <string>
#include <vector>

#include "parallel/distributed_system.hpp"

namespace activesurf {

// True when this build has PETSc; without it, constructing a PetscPreconditioner throws
// std::invalid_argument.
bool petsc_built();

class PetscPreconditioner {
 public:
  // `options`: PETSc options for the PC (PETSc's syntax), read before the environment's
  // PETSC_OPTIONS, which win.
  explicit PetscPreconditioner(std::string options);
  ~PetscPreconditioner();
  PetscPreconditioner(const PetscPreconditioner&) = delete;
  PetscPreconditioner& operator=(const PetscPreconditioner&) = delete;
  // Copies `values` (the local pattern of `system`, owned rows) into PETSc's matrix and sets
  // the preconditioner up; false when PETSc reports a failed setup (a zero pivot). Collective.
  bool factor(DistributedSystem& system, const std::vector<double>& values);
  // z = M^-1 r on owned vectors. Collective.
  void solve(const double* r, double* z) const;
  // The PC PETSc built (its type and settings), as PCView prints it; for benchmarks.
  std::string describe() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
  std::string options_;
};




}  // namespace activesurf
