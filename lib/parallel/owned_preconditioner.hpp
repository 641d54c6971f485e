#pragma once
#include <memory>
#include <string>
#include <vector>

#include "assembly/cell_block_factors.hpp"
#include "assembly/sparse_lu.hpp"
#include "assembly/linear_solvers.hpp"
#include "parallel/distributed_cell_schwarz.hpp"
#include "parallel/distributed_system.hpp"
#include "parallel/petsc_preconditioner.hpp"

namespace activesurf {

// The preconditioner of the distributed GMRES (OwnedBlocks, linear_solvers.hpp):
//   cells    each owned cell's own block (CellBlockFactors): cheapest to factorise (constant
//            per cell), but blind to all adhesion between cells; no communication;
//   rank     the rank's whole owned block — every owned cell with the adhesion among them —
//            factorised with UMFPACK (METIS nested dissection): exact on one rank, and on
//            several it leaves only the contacts cut by the partition to GMRES. Dearer to
//            factorise (fill across the contacts) but far fewer iterations on adhering
//            aggregates (docs/performance.md, Distributed cells); no communication;
//   overlap  each owned cell's block grown by one layer across her contacts
//            (DistributedCellSchwarz): the same preconditioner on every partition; its
//            setup fetches rows from the neighbouring ranks, its solve exchanges ghosts;
//   petsc    a PETSc preconditioner on the owned rows (PetscPreconditioner; builds with PETSc).
// factor and solve are collective (every rank calls them), whichever the kind.
class OwnedPreconditioner {
 public:
  // Throws std::invalid_argument for petsc in a build without PETSc (petsc_built()).
  explicit OwnedPreconditioner(OwnedBlocks kind, const std::string& petsc_options = {});
  ~OwnedPreconditioner();
  OwnedPreconditioner(OwnedPreconditioner&&) noexcept;
  // Factorises from `values` (the local pattern of `system`); false when singular.
  bool factor(DistributedSystem& system, const std::vector<double>& values);
  // z = M^-1 r on owned vectors.
  void solve(const double* r, double* z) const;
  OwnedBlocks kind() const { return kind_; }
  // What the PETSc preconditioner is (PCView), or the kind's name.
  std::string describe() const;

 private:
  OwnedBlocks kind_;
  CellBlockFactors cells_;
  DistributedCellSchwarz overlap_;
  // rank: the owned rows and columns of the local pattern, and where their values are.
  std::shared_ptr<const BlockPattern> pattern_of_;
  SparsePattern owned_;
  std::vector<sunindextype> from_;
  std::vector<double> values_;
  std::unique_ptr<SparseLU> lu_;
  std::unique_ptr<PetscPreconditioner> petsc_;
};

}  // namespace activesurf
