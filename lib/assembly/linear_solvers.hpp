#pragma once
#include <cstdint>
#include <exception>
#include <memory>
#include <string>

#include "assembly/mechanics_system.hpp"
#include "assembly/sundials_support.hpp"

namespace activesurf {

// The linear solvers behind one factory (YAML integrator.linear_solver, docs/yaml-reference.md),
// every one a SUNLinearSolver for the system's CSR Jacobian, so IDA and KINSOL attach any:
//   klu      SUNDIALS' KLU (sparse LU without dense kernels): best on small systems;
//   umfpack  UMFPACK (multifrontal LU with BLAS), METIS nested-dissection ordering of the
//            vertex graph: the direct solver for fine meshes (sparse_lu.hpp);
//   krylov   GMRES (SUNDIALS SPGMR, right preconditioned) whose preconditioner is each cell's
//            own diagonal block (positions and pressure, adhesion within the cell included)
//            factorised with UMFPACK: exact for isolated cells (one iteration), the
//            cell-cell adhesion coupling left to the iteration (or, with krylov_overlap, by
//            restricted additive Schwarz over the cells, OverlappingCellBlocks, whose
//            blocks take in the neighbours' contact faces). Matrix-based, so IDA keeps its
//            Jacobian reuse and c_j correction exactly as with the direct solvers;
//   auto     klu below `auto_threshold` unknowns, umfpack above (measured, docs/performance.md).
enum class LinearSolverKind { automatic, klu, umfpack, krylov };

// The preconditioner of the distributed GMRES (lib/parallel, OwnedPreconditioner), YAML
// integrator.distributed_preconditioner:
//   rank     the rank's whole owned block (every owned cell, the adhesion among them);
//   cells    each owned cell's own block (block Jacobi over the cells);
//   overlap  each owned cell's block grown by one layer across her contacts, the neighbours'
//            rows fetched from the ranks owning them (restricted additive Schwarz,
//            DistributedCellSchwarz): the serial krylov_overlap 1, on any partition.
enum class OwnedBlocks { rank, cells, overlap, petsc };
// "rank", "cells", "overlap" or "petsc"; throws std::invalid_argument naming the choices.
OwnedBlocks parse_owned_blocks(const std::string& name);
std::string owned_blocks_name(OwnedBlocks kind);

struct LinearSolverOptions {
  LinearSolverKind kind = LinearSolverKind::automatic;
  int auto_threshold = 3000;  // unknowns: where UMFPACK overtakes KLU
  int krylov_dimension = 20;  // GMRES restart length
  int krylov_restarts = 5;
  // krylov: layers of overlap of each cell's block (0: block Jacobi; OverlappingCellBlocks).
  int krylov_overlap = 0;
  // Distributed runs (lib/parallel): GMRES's preconditioner.
  OwnedBlocks distributed_blocks = OwnedBlocks::rank;
  // OwnedBlocks::petsc: PETSc's options for its preconditioner (PETSc's own syntax; the
  // environment's PETSC_OPTIONS are read after them and win). The default, measured best
  // (docs/performance.md, PETSc): MUMPS's distributed LU of the whole matrix — exact, so
  // GMRES's iterations do not depend on the partition, and lighter than the rank blocks'
  // UMFPACK factors, whose fill across the contacts each rank holds alone.
  std::string petsc_options = "-pc_type lu -pc_factor_mat_solver_type mumps";
};

// "auto", "klu", "umfpack" or "krylov"; throws std::invalid_argument naming the choices.
LinearSolverKind parse_linear_solver(const std::string& name);
std::string linear_solver_name(LinearSolverKind kind);
// The kind `automatic` resolves to for a system of this size.
LinearSolverKind resolve_linear_solver(const LinearSolverOptions& options, int unknowns);

// A new SUNLinearSolver of the resolved kind for matrices of the structure `blocks` (the
// system's current block pattern, kept alive by the solver).
SUNLinearSolver make_linear_solver(const LinearSolverOptions& options, std::shared_ptr<const BlockPattern> blocks,
                                   N_Vector y_template, SUNMatrix A, SUNContext ctx);

// The CSR matrix and linear solver an integrator owns. update() makes both for the system's
// cells when there are none or the cells changed (a new layout epoch), and says so, so the
// integrator attaches them. A new contact pattern alone keeps both, factorisation included:
// the integrator's Newton iteration goes on with the Jacobian of the old pattern (a missing
// or vanishing contact couples cells only at the potential's cut-off, where it is ~0), as it
// does between its own setups, and prepare_jacobian, called where the integrator evaluates its
// next Jacobian, moves matrix and solver to the new pattern. So a contact change costs no
// Jacobian evaluation and factorisation of its own (docs/performance.md, The serial
// factorisation kept across contact changes).
// SUNDIALS passes only a flag up from a failed linear-solver setup or solve. Our solvers
// (UMFPACK, cell-block Krylov) note why here (the exception's text; "out of memory" for
// std::bad_alloc), and the integrators add it to their error message. Reading clears it.
void note_linear_solver_failure(const std::exception& e);
std::string take_linear_solver_failure();

class LinearSolverSlot {
 public:
  LinearSolverSlot(LinearSolverOptions options, SUNContext ctx) : options_(options), ctx_(ctx) {}
  bool update(const MechanicsSystem& system, N_Vector y_template);
  // Before the Jacobian's values are written into J (the slot's matrix): J's structure is the
  // system's current pattern, reallocated and the solver told to analyse it anew when the
  // contacts changed it since the last call.
  void prepare_jacobian(const MechanicsSystem& system, SUNMatrix J);
  SUNMatrix matrix() const { return matrix_.m; }
  SUNLinearSolver solver() const { return solver_.s; }
  LinearSolverKind kind() const { return kind_; }

 private:
  LinearSolverOptions options_;
  SUNContext ctx_;
  std::uint64_t layout_epoch_ = 0;
  int pattern_version_ = -1;
  std::shared_ptr<const BlockPattern> blocks_;
  LinearSolverKind kind_ = LinearSolverKind::automatic;
  MatrixHandle matrix_;
  LinearSolverHandle solver_;
};

}  // namespace activesurf
