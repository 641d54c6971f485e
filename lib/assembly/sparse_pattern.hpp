#pragma once
#include <sundials/sundials_types.h>

#include <vector>

namespace activesurf {

// Compressed-sparse-row structure of a square matrix with sorted column indices.
struct SparsePattern {
  int size = 0;
  std::vector<sunindextype> row_ptr;  // size + 1
  std::vector<sunindextype> cols;

  sunindextype nnz() const { return row_ptr.empty() ? 0 : row_ptr.back(); }
  // Position of (row, col) in `cols`, or -1 when the entry is not in the pattern.
  sunindextype find(int row, int col) const;
};

// Builds a pattern from, for every row, the list of its columns (duplicates allowed).
SparsePattern pattern_from_rows(std::vector<std::vector<int>> rows);

// A CSR matrix being filled: values in pattern order. add() of an entry outside the pattern
// throws (an entry is never silently dropped).
class CsrFiller {
 public:
  CsrFiller(const SparsePattern& pattern, double* values) : p_(pattern), v_(values) {}
  void add(int row, int col, double value);
  // Adds values[0..n) to the n consecutive entries (row, col), ..., (row, col + n - 1): one
  // search per run instead of per entry (dofs of a vertex are consecutive columns).
  void add_run(int row, int col, const double* values, int n);
  const SparsePattern& pattern() const { return p_; }

 private:
  const SparsePattern& p_;
  double* v_;
};

}  // namespace activesurf
