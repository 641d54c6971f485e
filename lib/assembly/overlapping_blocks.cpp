#include "assembly/overlapping_blocks.hpp"

#include <algorithm>

namespace activesurf {

void OverlappingCellBlocks::build(const BlockPattern& blocks) {
  const SparsePattern& A = blocks.global();
  const Layout& layout = blocks.layout();
  subdomains_.clear();
  subdomains_.resize(blocks.num_cells());
  std::vector<int> local(A.size, -1);
  std::vector<char> pressure(A.size, 0);
  for (int p : layout.pressure_dofs)
    if (p >= 0) pressure[p] = 1;
  std::vector<char> in(A.size, 0);  // membership of the subdomain being grown (reset after each)
  for (int c = 0; c < blocks.num_cells(); ++c) {
    SchwarzSubdomain& s = subdomains_[c];
    // Grow by layers: every column the rows of the last layer reach.
    std::vector<int> members, frontier;
    for (int i = layout.offsets[c]; i < layout.offsets[c + 1]; ++i) members.push_back(i), frontier.push_back(i), in[i] = 1;
    for (int layer = 0; layer < overlap_; ++layer) {
      std::vector<int> next;
      for (int i : frontier)
        for (sunindextype k = A.row_ptr[i]; k < A.row_ptr[i + 1]; ++k) {
          const int j = static_cast<int>(A.cols[k]);
          if (!in[j]) in[j] = 1, next.push_back(j), members.push_back(j);
        }
      frontier = std::move(next);
    }
    for (int i : members) in[i] = 0;
    if (whole_cells_) {
      // Every cell the layers reached, whole (its pressure included).
      std::vector<int> touched;
      for (int i : members)
        touched.push_back(static_cast<int>(std::upper_bound(layout.offsets.begin(), layout.offsets.end(), i) -
                                           layout.offsets.begin()) - 1);
      std::sort(touched.begin(), touched.end());
      touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
      members.clear();
      for (int d : touched)
        for (int i = layout.offsets[d]; i < layout.offsets[d + 1]; ++i) members.push_back(i);
    }
    std::sort(members.begin(), members.end());
    s.dofs = std::move(members);
    s.own_first = static_cast<int>(std::lower_bound(s.dofs.begin(), s.dofs.end(), layout.offsets[c]) - s.dofs.begin());
    s.own_count = layout.offsets[c + 1] - layout.offsets[c];
    for (std::size_t l = 0; l < s.dofs.size(); ++l) local[s.dofs[l]] = static_cast<int>(l);
    const int n = static_cast<int>(s.dofs.size());
    s.pattern.size = n;
    s.pattern.row_ptr.assign(1, 0);
    DofGroups groups;
    for (int l = 0; l < n; ++l) {
      const int i = s.dofs[l];
      for (sunindextype k = A.row_ptr[i]; k < A.row_ptr[i + 1]; ++k) {
        const int j = local[A.cols[k]];
        if (j < 0) continue;
        s.pattern.cols.push_back(j);  // ascending: the global columns are, and the map keeps order
        s.source.push_back(static_cast<std::size_t>(k));
      }
      s.pattern.row_ptr.push_back(static_cast<sunindextype>(s.pattern.cols.size()));
      // A vertex's three unknowns enter together (their rows and columns share a pattern):
      // one group from its first; pressures go last in the ordering.
      const int owner = static_cast<int>(std::upper_bound(layout.offsets.begin(), layout.offsets.end(), i) -
                                         layout.offsets.begin()) - 1;
      if (pressure[i]) groups.last.push_back(l);
      else if ((i - layout.offsets[owner]) % 3 == 0) groups.vertex_first_dof.push_back(l);
    }
    for (int i : s.dofs) local[i] = -1;
    s.prepare(groups);
  }
}

bool OverlappingCellBlocks::factor(std::shared_ptr<const BlockPattern> blocks, const double* values) {
  if (blocks != blocks_) {
    blocks_ = std::move(blocks);
    build(*blocks_);
  }
  for (SchwarzSubdomain& s : subdomains_)
    if (!s.factor(values)) return false;
  return true;
}

void OverlappingCellBlocks::solve(const double* r, double* z) const {
  for (const SchwarzSubdomain& s : subdomains_) s.solve(r, z);
}

}  // namespace activesurf
