#include "parallel/cell_partition.hpp"

#include <metis.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace activesurf {

std::vector<int> partition_contiguous(const std::vector<int>& weights, int ranks) {
  const int n = static_cast<int>(weights.size());
  std::vector<int> owner(n, 0);
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  if (!(total > 0)) {
    for (int c = 0; c < n; ++c) owner[c] = static_cast<int>(static_cast<long>(c) * ranks / n);
    return owner;
  }
  double before = 0;
  for (int c = 0; c < n; ++c) {
    // The rank whose share of the total weight holds this cell's midpoint.
    const double mid = before + 0.5 * weights[c];
    owner[c] = std::min(ranks - 1, static_cast<int>(mid / total * ranks));
    before += weights[c];
  }
  return owner;
}

std::vector<int> partition_cells(const std::vector<int>& weights, const std::vector<std::pair<int, int>>& contacts,
                                 int ranks) {
  if (ranks < 1) throw std::invalid_argument("partition_cells: " + std::to_string(ranks) + " ranks");
  const int n = static_cast<int>(weights.size());
  if (ranks == 1 || n == 0) return std::vector<int>(n, 0);
  if (ranks >= n) {
    std::vector<int> owner(n);
    std::iota(owner.begin(), owner.end(), 0);
    return owner;
  }
  if (contacts.empty()) return partition_contiguous(weights, ranks);
  // METIS's CSR adjacency of the contact graph (both directions).
  std::vector<std::vector<idx_t>> adjacent(n);
  for (const auto& [i, j] : contacts) {
    if (i < 0 || j < 0 || i >= n || j >= n || i == j)
      throw std::invalid_argument("partition_cells: contact (" + std::to_string(i) + ", " + std::to_string(j) +
                                  ") is not a pair of distinct cells");
    adjacent[i].push_back(j);
    adjacent[j].push_back(i);
  }
  std::vector<idx_t> xadj{0}, adjncy, vwgt(weights.begin(), weights.end());
  for (auto& a : adjacent) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    adjncy.insert(adjncy.end(), a.begin(), a.end());
    xadj.push_back(static_cast<idx_t>(adjncy.size()));
  }
  idx_t nv = n, constraints = 1, parts = ranks, cut = 0;
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;  // the same partition on every rank
  std::vector<idx_t> part(n);
  const int status = METIS_PartGraphRecursive(&nv, &constraints, xadj.data(), adjncy.data(), vwgt.data(), nullptr,
                                              nullptr, &parts, nullptr, nullptr, options, &cut, part.data());
  std::vector<int> owner(part.begin(), part.end());
  // METIS may leave a part empty on tiny graphs; every rank should have work when it can.
  std::vector<int> count(ranks, 0);
  for (int r : owner) ++count[r];
  if (status != METIS_OK || std::count(count.begin(), count.end(), 0) > 0) return partition_contiguous(weights, ranks);
  return owner;
}

PartitionQuality partition_quality(const std::vector<int>& owners, const std::vector<int>& weights,
                                   const std::vector<std::pair<int, int>>& contacts, int ranks) {
  PartitionQuality q;
  for (const auto& [i, j] : contacts) q.cut += owners.at(i) != owners.at(j) ? 1 : 0;
  std::vector<double> load(ranks, 0.0);
  for (std::size_t c = 0; c < owners.size(); ++c) load.at(owners[c]) += weights.at(c);
  const double total = std::accumulate(load.begin(), load.end(), 0.0);
  // Ranks beyond the cell count stay empty by design: balance over the ranks that can work.
  const int working = std::min<int>(ranks, static_cast<int>(owners.size()));
  if (total > 0 && working > 0) q.imbalance = *std::max_element(load.begin(), load.end()) / (total / working);
  return q;
}

std::optional<std::vector<int>> better_partition(const std::vector<int>& owners, const std::vector<int>& weights,
                                                 const std::vector<std::pair<int, int>>& contacts, int ranks) {
  std::vector<int> fresh = partition_cells(weights, contacts, ranks);
  if (fresh == owners) return std::nullopt;
  const PartitionQuality now = partition_quality(owners, weights, contacts, ranks);
  const PartitionQuality then = partition_quality(fresh, weights, contacts, ranks);
  const bool fewer_cut = then.cut <= now.cut - 2 && then.cut <= 0.75 * now.cut && then.imbalance <= std::max(now.imbalance, 1.1);
  const bool better_balanced = then.imbalance <= now.imbalance - 0.1 && then.cut <= now.cut;
  if (fewer_cut || better_balanced) return fresh;
  return std::nullopt;
}

}  // namespace activesurf
