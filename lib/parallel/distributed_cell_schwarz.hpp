#pragma once
#include <memory>
#include <vector>

#include "assembly/block_pattern.hpp"
#include "assembly/schwarz_subdomain.hpp"
#include "parallel/distributed_system.hpp"

namespace activesurf {

// Restricted additive Schwarz over distributed cells, one layer of overlap: the serial
// OverlappingCellBlocks(1) with the cells on any rank. Owned cell I's subdomain is its own
// unknowns and every unknown its rows couple to — the control points of the neighbours'
// elements in contact with I, owned here or ghosts. The rows of a ghost's unknowns are not
// assembled here (a ghost's own terms are evaluated by its owner only), so they are fetched
// from the owning rank: which rows, and their columns, once per contact pattern; their values
// at every factorisation. Each subdomain is factorised with UMFPACK and applied without
// communication but one ghost exchange of the right-hand side; each owned unknown takes its
// own cell's local solution. The subdomains, and so the preconditioner, are the serial one's
// whatever the partition (up to the rounding of the factorisations' orderings).
class DistributedCellSchwarz {
 public:
  // Factorises from `values` (the local pattern of `system`); false when a subdomain here is
  // singular. Collective: the rows travel between neighbouring ranks, and when any rank's
  // pattern changed every rank builds its subdomains again.
  bool factor(DistributedSystem& system, const std::vector<double>& values);
  // z = M^-1 r on owned vectors. Collective (the ghost entries of r are exchanged).
  void solve(const double* r, double* z) const;
  // Unknowns of owned cell k's subdomain (after factor), for tests.
  int subdomain_size(int k) const { return static_cast<int>(subdomains_.at(k).dofs.size()); }

 private:
  void build(DistributedSystem& system);

  DistributedSystem* system_ = nullptr;
  std::shared_ptr<const BlockPattern> pattern_of_;
  std::vector<int> neighbours_;
  // Per neighbour: the positions in our local values of the rows it asked for, in its order.
  std::vector<std::vector<sunindextype>> rows_sent_;
  std::vector<double> values_;  // this rank's local values followed by the fetched rows'
  std::vector<SchwarzSubdomain> subdomains_;
  mutable std::vector<double> r_local_;
};

}  // namespace activesurf
