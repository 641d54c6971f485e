#pragma once
#include <memory>
#include <vector>

#include "assembly/block_pattern.hpp"
#include "assembly/schwarz_subdomain.hpp"

namespace activesurf {

// Restricted additive Schwarz over the cells: cell I's subdomain S_I is its own unknowns and
// `overlap` layers of the unknowns the matrix couples them to — one layer adds the control
// points of the neighbours' elements in contact with I (the adhesion's coupling blocks), a
// second those cells' pressures and the next rings. The local matrix A[S_I, S_I] is read from
// the global CSR values and factorised with UMFPACK (METIS ordering, analysed once per
// pattern); the preconditioner is z = sum_I R_I^T A[S_I, S_I]^-1 r[S_I], where R_I^T keeps
// the local solution on I's own unknowns only ("restricted": each unknown is written by one
// subdomain, no weights). overlap 0 is block Jacobi over the cells (CellBlockFactors). A
// subdomain that covers every cell coupled to I is exact for I's unknowns: an isolated cell,
// or a doublet with enough overlap, is solved in one GMRES iteration.
class OverlappingCellBlocks {
 public:
  // whole_cells: every cell the overlap reaches enters whole (a cell and her neighbours).
  explicit OverlappingCellBlocks(int overlap, bool whole_cells = false) : overlap_(overlap), whole_cells_(whole_cells) {}
  // Factorises the subdomains of every cell of the pattern; false when one is singular. A
  // new pattern builds the subdomains again.
  bool factor(std::shared_ptr<const BlockPattern> blocks, const double* values);
  void solve(const double* r, double* z) const;
  // Unknowns of cell c's subdomain (after factor), for tests and benchmarks.
  int subdomain_size(int c) const { return static_cast<int>(subdomains_.at(c).dofs.size()); }

 private:
  void build(const BlockPattern& blocks);

  int overlap_;
  bool whole_cells_;
  std::shared_ptr<const BlockPattern> blocks_;
  std::vector<SchwarzSubdomain> subdomains_;
};

}  // namespace activesurf
