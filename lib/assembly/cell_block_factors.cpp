#include "assembly/cell_block_factors.hpp"

namespace activesurf {

bool CellBlockFactors::factor(std::shared_ptr<const BlockPattern> blocks, int cells, const double* values) {
  if (blocks != blocks_ || static_cast<int>(lu_.size()) != cells) {
    blocks_ = std::move(blocks);
    values_.assign(cells, {});
    lu_.clear();
    lu_.resize(cells);
  }
  for (int cell = 0; cell < cells; ++cell) {
    if (!lu_[cell]) {
      const CellPattern& p = blocks_->cell(cell);
      DofGroups g;
      for (int a = 0; a < p.num_vertices(); ++a) g.vertex_first_dof.push_back(3 * a);
      if (p.has_pressure()) g.last.push_back(3 * p.num_vertices());
      values_[cell].resize(p.nnz());
      lu_[cell] = std::make_unique<SparseLU>(p.pattern(), nested_dissection_ordering(p.pattern(), g));
    }
    blocks_->gather_cell(values, cell, values_[cell].data());
    if (lu_[cell]->factor(values_[cell].data()) != 0) return false;
  }
  return true;
}

void CellBlockFactors::solve(const double* r, double* z) const {
  const Layout& layout = blocks_->layout();
  for (std::size_t cell = 0; cell < lu_.size(); ++cell)
    lu_[cell]->solve(r + layout.offsets[cell], z + layout.offsets[cell]);
}

}  // namespace activesurf
