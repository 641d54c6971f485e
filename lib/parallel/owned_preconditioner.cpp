#include "parallel/owned_preconditioner.hpp"

namespace activesurf {

OwnedPreconditioner::OwnedPreconditioner(OwnedBlocks kind, const std::string& petsc_options) : kind_(kind) {
  if (kind_ == OwnedBlocks::petsc) petsc_ = std::make_unique<PetscPreconditioner>(petsc_options);
}

OwnedPreconditioner::~OwnedPreconditioner() = default;
OwnedPreconditioner::OwnedPreconditioner(OwnedPreconditioner&&) noexcept = default;

std::string OwnedPreconditioner::describe() const { return petsc_ ? petsc_->describe() : owned_blocks_name(kind_); }

bool OwnedPreconditioner::factor(DistributedSystem& system, const std::vector<double>& values) {
  if (petsc_) return petsc_->factor(system, values);
  if (kind_ == OwnedBlocks::overlap) return overlap_.factor(system, values);
  const MechanicsSystem& local = system.local();
  const int owned_cells = static_cast<int>(system.owned_cells().size());
  if (kind_ == OwnedBlocks::cells) return cells_.factor(local.block_pattern(), owned_cells, values.data());
  if (pattern_of_ != local.block_pattern()) {
    // The owned rows and columns: owned dofs come first in the local layout.
    pattern_of_ = local.block_pattern();
    const SparsePattern& p = local.pattern();
    const int n = system.owned_size();
    owned_ = SparsePattern{};
    owned_.size = n;
    owned_.row_ptr.assign(1, 0);
    from_.clear();
    for (int i = 0; i < n; ++i) {
      for (auto e = p.row_ptr[i]; e < p.row_ptr[i + 1]; ++e)
        if (p.cols[e] < n) {
          owned_.cols.push_back(p.cols[e]);
          from_.push_back(e);
        }
      owned_.row_ptr.push_back(static_cast<sunindextype>(owned_.cols.size()));
    }
    DofGroups groups;
    for (int k = 0; k < owned_cells; ++k) {
      for (int a = 0; a < local.cell(k).num_vertices(); ++a) groups.vertex_first_dof.push_back(local.first_dof(k) + 3 * a);
      if (local.pressure_dof(k) >= 0) groups.last.push_back(local.pressure_dof(k));
    }
    if (n > 0) {
      reanalyse(lu_, owned_, nested_dissection_ordering(owned_, groups));
    } else {
      lu_.reset();
    }
    values_.resize(from_.size());
  }
  if (!lu_) return true;  // a rank without cells
  for (std::size_t k = 0; k < from_.size(); ++k) values_[k] = values[from_[k]];
  return lu_->factor(values_.data()) == 0;
}

void OwnedPreconditioner::solve(const double* r, double* z) const {
  if (petsc_) petsc_->solve(r, z);
  else if (kind_ == OwnedBlocks::overlap) overlap_.solve(r, z);
  else if (kind_ == OwnedBlocks::cells) cells_.solve(r, z);
  else if (lu_) lu_->solve(r, z);
}

}  // namespace activesurf
