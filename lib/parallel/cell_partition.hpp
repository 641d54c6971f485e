#pragma once
#include <optional>
#include <utility>
#include <vector>

namespace activesurf {

// Which rank owns each cell (whole cells per rank, docs/design.md §4). Balanced by `weights` (the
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

// How good a partition is for the distributed solve: the contacts it cuts (each one a pair of
// ghosts and coupling the per-rank preconditioner misses) and the heaviest rank's weight over
// the mean (1 = balanced; the slowest rank sets the pace).
struct PartitionQuality {
  int cut = 0;
  double imbalance = 1;
};
PartitionQuality partition_quality(const std::vector<int>& owners, const std::vector<int>& weights,
                                   const std::vector<std::pair<int, int>>& contacts, int ranks);

// Rebalancing when the contact graph has changed since `owners` were chosen: a fresh
// partition_cells when it cuts clearly fewer contacts (at least 2 and a quarter fewer) with no
// rank more than 10% above the mean (or no worse than now), or balances clearly better
// (imbalance lower by 0.1) without cutting more;
// nothing otherwise, since moving cells costs a restart of the integrator. Deterministic like
// partition_cells.
std::optional<std::vector<int>> better_partition(const std::vector<int>& owners, const std::vector<int>& weights,
                                                 const std::vector<std::pair<int, int>>& contacts, int ranks);

}  // namespace activesurf
