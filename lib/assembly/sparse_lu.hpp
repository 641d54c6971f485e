#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "assembly/sparse_pattern.hpp"

namespace activesurf {

// The unknowns of a Jacobian grouped for ordering: 3-dof vertex groups (x, y, z of a control
// vertex, which share their rows' patterns) and single dofs to eliminate last (pressures,
// whose rows and columns are full over their cell).
struct DofGroups {
  std::vector<int> vertex_first_dof;
  std::vector<int> last;
};

// A fill-reducing ordering of a pattern: METIS nested dissection of the vertex graph (two
// vertices adjacent when any of their dofs couple), expanded to dofs, the `last` dofs at the
// end. Nested dissection suits the surface meshes' 2D-like graphs better than minimum degree
// (UMFPACK's own AMD: 1.9x the factorisation flops at level 5, docs/performance.md), and
// ordering the 3x smaller vertex graph is cheap.
std::vector<std::int64_t> nested_dissection_ordering(const SparsePattern& pattern, const DofGroups& groups);

// Sparse LU of a matrix in a fixed CSR pattern with UMFPACK (multifrontal, dense kernels in
// BLAS — OpenBLAS on Debian when libopenblas0 is installed). The symbolic analysis (with the
// given column ordering, UMFPACK's symmetric strategy: the pattern is symmetric) is done once
// and reused by every factorisation of new values in the same pattern. CSR arrays are handed
// to UMFPACK as the CSC arrays of the transpose, and solves use the transposed system, so no
// copy is made. The pattern arrays must outlive the factorisation.
class SparseLU {
 public:
  SparseLU(const SparsePattern& pattern, std::vector<std::int64_t> ordering);
  ~SparseLU();
  SparseLU(const SparseLU&) = delete;
  SparseLU& operator=(const SparseLU&) = delete;

  // Factorises the matrix with these values (pattern order). Returns 0, or 1 when the matrix
  // is singular (recoverable: the caller may retry with another matrix); throws on errors
  // such as running out of memory, naming UMFPACK's status.
  int factor(const double* values);
  // x = A^{-1} b with the last factorisation (x and b must not alias).
  void solve(const double* b, double* x) const;

  int size() const { return size_; }
  double factorisation_flops() const { return flops_; }

 private:
  const SparsePattern& pattern_;
  std::vector<std::int64_t> ordering_;
  int size_;
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  const double* values_ = nullptr;
  double flops_ = 0;
  std::vector<double> control_;
};

// Replaces `lu` by the analysis of a new structure (pattern, ordering). The old factors are
// freed first and SuiteSparse's block cache emptied (suitesparse_memory.hpp): its blocks are
// sized for the old structure, and the whole sheet's factors (~1 GB) must not be held beside
// the new ones. `lu` may be empty (the first analysis: nothing to free).
void reanalyse(std::unique_ptr<SparseLU>& lu, const SparsePattern& pattern, std::vector<std::int64_t> ordering);

}  // namespace activesurf
