#include "parallel/distributed_surfaces.hpp"

#include <Eigen/Dense>

#include "parallel/all_gathered.hpp"

namespace activesurf {

std::vector<char> cells_near_owned(const DistributedSystem& d, const MechanicsSystem& whole, const double* state) {
  const int n = whole.num_cells();
  std::vector<Eigen::Vector3d> lo(n), hi(n);
  for (int c = 0; c < n; ++c) {
    const Eigen::Map<const Eigen::Matrix3Xd> X(state + whole.first_dof(c), 3, whole.cell(c).num_vertices());
    lo[c] = X.rowwise().minCoeff();
    hi[c] = X.rowwise().maxCoeff();
  }
  std::vector<char> near(n, 0);
  for (int a : d.owned_cells()) near[a] = 1;
  for (int b = 0; b < n; ++b)
    for (int a : d.owned_cells())
      if (!near[b] && (lo[a].array() <= hi[b].array()).all() && (lo[b].array() <= hi[a].array()).all()) near[b] = 1;
  return near;
}

std::set<ElementCrossing> united_crossings(const DistributedSystem& d, const std::set<ElementCrossing>& found) {
  std::vector<int> mine;
  for (const ElementCrossing& p : found)
    if (d.owner(p[0]) == d.rank()) mine.insert(mine.end(), p.begin(), p.end());
  const std::vector<int> all = all_gathered(d.comm(), mine, MPI_INT, "MPI_Allgatherv (crossings)");
  std::set<ElementCrossing> out;
  for (std::size_t k = 0; k + 3 < all.size(); k += 4) out.insert({all[k], all[k + 1], all[k + 2], all[k + 3]});
  return out;
}

}  // namespace activesurf
