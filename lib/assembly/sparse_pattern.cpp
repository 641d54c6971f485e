#include "assembly/sparse_pattern.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace activesurf {

sunindextype SparsePattern::find(int row, int col) const {
  const auto begin = cols.begin() + row_ptr[row], end = cols.begin() + row_ptr[row + 1];
  const auto it = std::lower_bound(begin, end, static_cast<sunindextype>(col));
  return (it != end && *it == col) ? static_cast<sunindextype>(it - cols.begin()) : -1;
}

SparsePattern pattern_from_rows(std::vector<std::vector<int>> rows) {
  SparsePattern p;
  p.size = static_cast<int>(rows.size());
  p.row_ptr.assign(rows.size() + 1, 0);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    auto& c = rows[r];
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    p.row_ptr[r + 1] = p.row_ptr[r] + static_cast<sunindextype>(c.size());
  }
  p.cols.reserve(p.row_ptr.back());
  for (const auto& c : rows) p.cols.insert(p.cols.end(), c.begin(), c.end());
  return p;
}

namespace {
[[noreturn]] void outside_pattern(int row, int col) {
  throw std::logic_error("matrix entry (" + std::to_string(row) + ", " + std::to_string(col) +
                         ") is outside the sparsity pattern");
}
}  // namespace

void CsrFiller::add(int row, int col, double value) {
  const sunindextype k = p_.find(row, col);
  if (k < 0) outside_pattern(row, col);
  v_[k] += value;
}

void CsrFiller::add_run(int row, int col, const double* values, int n) {
  const sunindextype k = p_.find(row, col);
  if (k < 0) outside_pattern(row, col);
  // Sorted unique columns: the run is present iff its last column sits n - 1 places later.
  const sunindextype last = k + n - 1;
  if (last >= p_.row_ptr[row + 1] || p_.cols[last] != col + n - 1) outside_pattern(row, col + n - 1);
  for (int i = 0; i < n; ++i) v_[k + i] += values[i];
}

}  // namespace activesurf
