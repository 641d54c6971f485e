#pragma once
#include <utility>
#include <vector>

namespace activesurf {

// Which rank owns each cell (whole cells per rank, DESIGN.md §4). Balanced by `weights` (the
// cells' control-vertex counts: the work per cell) and, where the cells are coupled, cutting
// as few of the `contacts` (cell pairs, i < j) as METIS's recursive bisection finds, so that
// few neighbours are ghosts on another rank. With ranks >= cells every cell has a rank of her
// own (ranks beyond the cell count stay empty); one rank owns everything. Deterministic: the
// same input gives the same owners on every rank.
std::vector<int> partition_cells(const std::vector<int>& weights, const std::vector<std::pair<int, int>>& contacts,
                                 int ranks);

// Cells in index order cut into `ranks` consecutive runs of about equal weight: the fallback
// when there is no contact graph to follow.
std::vector<int> partition_contiguous(const std::vector<int>& weights, int ranks);

}  // namespace activesurf
