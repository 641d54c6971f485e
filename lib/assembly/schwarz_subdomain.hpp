#pragma once
#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

#include "assembly/sparse_lu.hpp"

namespace activesurf {

// One subdomain of a restricted additive Schwarz preconditioner over the cells
// (OverlappingCellBlocks serially, DistributedCellSchwarz across ranks): a cell's unknowns
// and her overlap, the matrix A[S, S] gathered from a values array, its UMFPACK factors, and
// the restricted solve that keeps the local solution on the cell's own unknowns only.
struct SchwarzSubdomain {
  std::vector<int> dofs;               // ascending, in the numbering of the vectors solved
  int own_first = 0, own_count = 0;    // the cell's own unknowns: dofs[own_first ...] (contiguous)
  SparsePattern pattern;               // A[S, S]
  std::vector<std::size_t> source;     // per local entry: its position in the values array
  std::vector<double> values;
  std::unique_ptr<SparseLU> lu;
  mutable std::vector<double> rhs, solution;

  // After dofs, pattern and source are set: the buffers and the analysed LU.
  void prepare(const DofGroups& groups) {
    values.resize(source.size());
    rhs.resize(dofs.size());
    solution.resize(dofs.size());
    lu = std::make_unique<SparseLU>(pattern, nested_dissection_ordering(pattern, groups));
  }
  // Factorises A[S, S] from the values array; false when singular.
  bool factor(const double* all_values) {
    for (std::size_t e = 0; e < source.size(); ++e) values[e] = all_values[source[e]];
    return lu->factor(values.data()) == 0;
  }
  // z[own] = (A[S, S]^-1 r[S])[own].
  void solve(const double* r, double* z) const {
    for (std::size_t l = 0; l < dofs.size(); ++l) rhs[l] = r[dofs[l]];
    lu->solve(rhs.data(), solution.data());
    std::copy_n(solution.begin() + own_first, own_count, z + dofs[own_first]);
  }
};

}  // namespace activesurf
