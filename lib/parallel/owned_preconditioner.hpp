#pragma once
#include <memory>
#include <vector>

#include "assembly/cell_block_factors.hpp"
#include "assembly/sparse_lu.hpp"
#include "parallel/distributed_system.hpp"

namespace activesurf {

// The preconditioner of the distributed GMRES: a direct factorisation of diagonal blocks of
// the Newton matrix that live on this rank, so applying it needs no communication.
//   cells  each owned cell's own block (CellBlockFactors): cheapest to factorise (constant
//          per cell), but blind to all adhesion between cells;
//   rank   the rank's whole owned block — every owned cell with the adhesion among them —
//          factorised with UMFPACK (METIS nested dissection): exact on one rank, and on
//          several it leaves only the contacts cut by the partition to GMRES. Dearer to
//          factorise (fill across the contacts) but far fewer iterations on adhering
//          aggregates (docs/performance.md, Distributed cells).
enum class OwnedBlocks { cells, rank };

class OwnedPreconditioner {
 public:
  explicit OwnedPreconditioner(OwnedBlocks kind) : kind_(kind) {}
  // Factorises from `values` (the local pattern of `system`); false when singular.
  bool factor(const DistributedSystem& system, const std::vector<double>& values);
  // z = M^-1 r on owned vectors.
  void solve(const double* r, double* z) const;
  OwnedBlocks kind() const { return kind_; }

 private:
  OwnedBlocks kind_;
  CellBlockFactors cells_;
  // rank: the owned rows and columns of the local pattern, and where their values are.
  std::shared_ptr<const BlockPattern> pattern_of_;
  SparsePattern owned_;
  std::vector<sunindextype> from_;
  std::vector<double> values_;
  std::unique_ptr<SparseLU> lu_;
};

}  // namespace activesurf
