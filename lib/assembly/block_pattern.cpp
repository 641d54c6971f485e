#include "assembly/block_pattern.hpp"

#include <algorithm>
#include <stdexcept>

namespace activesurf {

int CouplingBlock::find(int a, int b) const {
  const auto begin = cols.begin() + row_ptr[a], end = cols.begin() + row_ptr[a + 1];
  const auto it = std::lower_bound(begin, end, b);
  return (it != end && *it == b) ? static_cast<int>(it - cols.begin()) : -1;
}

CouplingBlock coupling_of_element_pairs(int cell_i, const CellPattern& I, int cell_j, const CellPattern& J,
                                        const BasisTable& table_j, const std::vector<std::pair<int, int>>& element_pairs) {
  // Partners of every element of I; then per vertex a of I the union of the controls of the
  // partners of the elements holding a, collected with a stamp per vertex of J (no sort of
  // the element-pair x control-pair products, which run into the millions on fine meshes).
  std::vector<std::vector<int>> partners;
  for (const auto& [e, f] : element_pairs) {
    if (e >= static_cast<int>(partners.size())) partners.resize(e + 1);
    partners[e].push_back(f);
  }
  CouplingBlock b;
  b.cell_i = cell_i;
  b.cell_j = cell_j;
  b.row_ptr.assign(I.num_vertices() + 1, 0);
  std::vector<int> stamp(J.num_vertices(), -1), row;
  for (int a = 0; a < I.num_vertices(); ++a) {
    row.clear();
    for (int e : I.elements_of_vertex(a)) {
      if (e >= static_cast<int>(partners.size())) continue;
      for (int f : partners[e])
        for (int v : table_j.controls(f))
          if (stamp[v] != a) {
            stamp[v] = a;
            row.push_back(v);
          }
    }
    std::sort(row.begin(), row.end());
    b.cols.insert(b.cols.end(), row.begin(), row.end());
    b.row_ptr[a + 1] = static_cast<int>(b.cols.size());
  }
  return b;
}

CouplingBlock self_coupling_of_element_pairs(int cell, const CellPattern& pattern, const BasisTable& table,
                                             const std::vector<std::pair<int, int>>& element_pairs) {
  std::vector<std::pair<int, int>> both = element_pairs;
  for (const auto& [e, f] : element_pairs) both.push_back({f, e});
  CouplingBlock all = coupling_of_element_pairs(cell, pattern, cell, pattern, table, both);
  CouplingBlock b;
  b.cell_i = b.cell_j = cell;
  b.row_ptr.assign(all.row_ptr.size(), 0);
  for (int a = 0; a + 1 < static_cast<int>(all.row_ptr.size()); ++a) {
    for (int k = all.row_ptr[a]; k < all.row_ptr[a + 1]; ++k)
      if (pattern.pattern().find(3 * a, 3 * all.cols[k]) < 0) b.cols.push_back(all.cols[k]);
    b.row_ptr[a + 1] = static_cast<int>(b.cols.size());
  }
  return b;
}

BlockPattern::BlockPattern(const Layout& layout, std::vector<std::shared_ptr<const CellPattern>> cells,
                           std::vector<CouplingBlock> couplings)
    : layout_(layout), cells_(std::move(cells)), couplings_(std::move(couplings)) {
  const int n = layout_.size();
  if (static_cast<int>(cells_.size()) != layout_.num_cells())
    throw std::invalid_argument("BlockPattern: one cell pattern per cell of the layout is required");
  for (int c = 0; c < num_cells(); ++c)
    if (layout_.offsets[c + 1] - layout_.offsets[c] != cells_[c]->size())
      throw std::invalid_argument("BlockPattern: cell " + std::to_string(c) + "'s pattern does not match its dofs");

  // Coupling columns of every global row.
  std::vector<std::vector<sunindextype>> extra(n);
  for (const auto& b : couplings_) {
    const int oi = layout_.offsets[b.cell_i], oj = layout_.offsets[b.cell_j];
    for (int a = 0; a + 1 < static_cast<int>(b.row_ptr.size()); ++a)
      for (int e = b.row_ptr[a]; e < b.row_ptr[a + 1]; ++e)
        for (int k = 0; k < 3; ++k)
          for (int l = 0; l < 3; ++l) {
            extra[oi + 3 * a + k].push_back(oj + 3 * b.cols[e] + l);
            if (!b.is_self()) extra[oj + 3 * b.cols[e] + k].push_back(oi + 3 * a + l);
          }
  }
  global_.size = n;
  global_.row_ptr.assign(n + 1, 0);
  for (int c = 0; c < num_cells(); ++c) {
    const SparsePattern& p = cells_[c]->pattern();
    for (int i = 0; i < p.size; ++i) {
      auto& x = extra[layout_.offsets[c] + i];
      std::sort(x.begin(), x.end());
      global_.row_ptr[layout_.offsets[c] + i + 1] = (p.row_ptr[i + 1] - p.row_ptr[i]) + static_cast<sunindextype>(x.size());
    }
  }
  for (int r = 0; r < n; ++r) global_.row_ptr[r + 1] += global_.row_ptr[r];
  global_.cols.resize(global_.row_ptr[n]);
  cell_positions_.resize(num_cells());
  for (int c = 0; c < num_cells(); ++c) {
    const SparsePattern& p = cells_[c]->pattern();
    const sunindextype o = layout_.offsets[c];
    auto& pos = cell_positions_[c];
    pos.resize(p.nnz());
    for (int i = 0; i < p.size; ++i) {
      // Merge the row's own sorted columns with its sorted coupling columns (disjoint ranges).
      const auto& x = extra[o + i];
      sunindextype out = global_.row_ptr[o + i];
      std::size_t xi = 0;
      for (auto k = p.row_ptr[i]; k < p.row_ptr[i + 1]; ++k) {
        const sunindextype col = o + p.cols[k];
        while (xi < x.size() && x[xi] < col) global_.cols[out++] = x[xi++];
        if (xi < x.size() && x[xi] == col)  // only a self-coupling block can reach its own cell
          throw std::invalid_argument("BlockPattern: cell " + std::to_string(c) +
                                      "'s self-coupling block overlaps its own block");
        pos[k] = out;
        global_.cols[out++] = col;
      }
      while (xi < x.size()) global_.cols[out++] = x[xi++];
    }
  }
  forward_.resize(couplings_.size());
  transposed_.resize(couplings_.size());
  for (std::size_t q = 0; q < couplings_.size(); ++q) {
    const auto& b = couplings_[q];
    const int oi = layout_.offsets[b.cell_i], oj = layout_.offsets[b.cell_j];
    forward_[q].resize(3 * b.cols.size());
    transposed_[q].resize(b.is_self() ? 0 : 3 * b.cols.size());
    for (int a = 0; a + 1 < static_cast<int>(b.row_ptr.size()); ++a)
      for (int e = b.row_ptr[a]; e < b.row_ptr[a + 1]; ++e)
        for (int k = 0; k < 3; ++k) {
          forward_[q][3 * e + k] = global_.find(oi + 3 * a + k, oj + 3 * b.cols[e]);
          if (!b.is_self()) transposed_[q][3 * e + k] = global_.find(oj + 3 * b.cols[e] + k, oi + 3 * a);
        }
  }
}

BlockValues BlockPattern::make_values() const {
  BlockValues v;
  for (const auto& c : cells_) v.cells.emplace_back(c->nnz(), 0.0);
  for (const auto& b : couplings_) v.couplings.emplace_back(9 * b.cols.size(), 0.0);
  return v;
}

void BlockPattern::scatter(const BlockValues& blocks, double* global_values) const {
  for (int c = 0; c < num_cells(); ++c) {
    const auto& pos = cell_positions_[c];
    const double* v = blocks.cells[c].data();
    for (std::size_t k = 0; k < pos.size(); ++k) global_values[pos[k]] = v[k];
  }
  for (std::size_t q = 0; q < couplings_.size(); ++q) {
    const double* v = blocks.couplings[q].data();
    const bool self = couplings_[q].is_self();
    for (std::size_t e = 0; e < couplings_[q].cols.size(); ++e)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) {
          global_values[forward_[q][3 * e + k] + l] = v[9 * e + 3 * k + l];
          if (!self) global_values[transposed_[q][3 * e + l] + k] = v[9 * e + 3 * k + l];
        }
  }
}

void BlockPattern::gather_cell(const double* global_values, int c, double* local_values) const {
  const auto& pos = cell_positions_[c];
  for (std::size_t k = 0; k < pos.size(); ++k) local_values[k] = global_values[pos[k]];
}

}  // namespace activesurf
