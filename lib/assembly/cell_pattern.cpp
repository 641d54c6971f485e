#include "assembly/cell_pattern.hpp"

#include <algorithm>

namespace activesurf {

CellPattern::CellPattern(const BasisTable& table, bool pressure_dof) : has_pressure_(pressure_dof) {
  int n = 0;
  for (int e = 0; e < table.num_elements(); ++e)
    for (int a : table.controls(e)) n = std::max(n, a + 1);
  num_vertices_ = n;
  std::vector<std::vector<int>> vertex_adj(n);
  std::vector<std::vector<int>> vertex_elements(n);
  for (int e = 0; e < table.num_elements(); ++e) {
    const auto c = table.controls(e);
    for (int a : c) {
      vertex_adj[a].insert(vertex_adj[a].end(), c.begin(), c.end());
      vertex_elements[a].push_back(e);
    }
  }
  vertex_element_start_.push_back(0);
  for (const auto& list : vertex_elements) {
    vertex_elements_.insert(vertex_elements_.end(), list.begin(), list.end());
    vertex_element_start_.push_back(static_cast<int>(vertex_elements_.size()));
  }
  const int pressure = 3 * n;
  std::vector<std::vector<int>> rows(3 * n + (pressure_dof ? 1 : 0));
  for (int a = 0; a < n; ++a) {
    auto& adj = vertex_adj[a];
    std::sort(adj.begin(), adj.end());
    adj.erase(std::unique(adj.begin(), adj.end()), adj.end());
    std::vector<int> cols;
    cols.reserve(3 * adj.size() + 1);
    for (int b : adj)
      for (int l = 0; l < 3; ++l) cols.push_back(3 * b + l);
    if (pressure_dof) cols.push_back(pressure);
    for (int k = 0; k < 3; ++k) rows[3 * a + k] = cols;
  }
  if (pressure_dof)
    for (int i = 0; i <= pressure; ++i) rows[pressure].push_back(i);  // includes the (zero) diagonal
  pattern_ = pattern_from_rows(std::move(rows));

  for (int e = 0; e < table.num_elements(); ++e) {
    const auto c = table.controls(e);
    const int K = static_cast<int>(c.size());
    controls_per_element_.push_back(K);
    element_start_.push_back(slots_.size());
    for (int i = 0; i < K; ++i) {
      const auto begin = pattern_.cols.begin() + pattern_.row_ptr[3 * c[i]];
      const auto end = pattern_.cols.begin() + pattern_.row_ptr[3 * c[i] + 1];
      for (int j = 0; j < K; ++j) {
        const auto it = std::lower_bound(begin, end, static_cast<sunindextype>(3 * c[j]));
        slots_.push_back(static_cast<int>(it - begin));
      }
    }
  }
}

}  // namespace activesurf
