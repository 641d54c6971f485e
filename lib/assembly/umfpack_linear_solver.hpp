#pragma once
#include <memory>

#include "assembly/block_pattern.hpp"
#include "assembly/sparse_lu.hpp"
#include "assembly/sundials_support.hpp"

namespace activesurf {

// The dof groups of a block pattern (every cell's vertices, pressures last) for ordering.
DofGroups dof_groups(const BlockPattern& blocks);

// A direct SUNLinearSolver (SUNLINEARSOLVER_DIRECT) on the global CSR matrix: SparseLU with
// the nested-dissection ordering, analysed on the first setup and reused after.
SUNLinearSolver make_umfpack_solver(std::shared_ptr<const BlockPattern> blocks, SUNContext ctx);
// A new structure (the contacts changed) for the next setup, which orders and analyses it
// anew; the factorisation of the old one still solves until then.
void set_umfpack_pattern(SUNLinearSolver S, std::shared_ptr<const BlockPattern> blocks);

// GMRES preconditioned by every cell's own block, or with overlap > 0 by restricted additive
// Schwarz over the cells (OverlappingCellBlocks) (SUNLINEARSOLVER_MATRIX_ITERATIVE).
SUNLinearSolver make_block_krylov_solver(std::shared_ptr<const BlockPattern> blocks, N_Vector y_template,
                                         int krylov_dimension, int restarts, int overlap, SUNContext ctx);
// As set_umfpack_pattern: the cell blocks (or subdomains) of the next setup are the new ones.
void set_block_krylov_pattern(SUNLinearSolver S, std::shared_ptr<const BlockPattern> blocks);

}  // namespace activesurf
