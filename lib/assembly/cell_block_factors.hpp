#pragma once
#include <memory>
#include <vector>

#include "assembly/block_pattern.hpp"
#include "assembly/sparse_lu.hpp"

namespace activesurf {

// The cell-block preconditioner's work: the diagonal blocks of the first `cells` cells of a
// block pattern (each cell's positions and pressure, adhesion within the cell included), read
// from the matrix's CSR values and factorised on their own with UMFPACK (METIS ordering,
// analysed once per pattern), then solved block by block. Used by the serial Krylov solver
// (every cell) and the distributed one (a rank's own cells, its ghosts left out).
class CellBlockFactors {
 public:
  // Factorises the blocks; false when one is singular. A new pattern starts again.
  bool factor(std::shared_ptr<const BlockPattern> blocks, int cells, const double* values);
  // z = block-diagonal^-1 r over the factorised cells (offsets of the pattern's layout).
  void solve(const double* r, double* z) const;

 private:
  std::shared_ptr<const BlockPattern> blocks_;
  std::vector<std::vector<double>> values_;
  std::vector<std::unique_ptr<SparseLU>> lu_;
};

}  // namespace activesurf
