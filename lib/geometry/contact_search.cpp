#include "geometry/contact_search.hpp"

#include <algorithm>
#include <nanoflann.hpp>
#include <memory>
#include <tuple>

#include "geometry/surface_integrals.hpp"

namespace activesurf {

bool ElementPair::operator<(const ElementPair& o) const {
  return std::tie(cell_i, element_i, cell_j, element_j) < std::tie(o.cell_i, o.element_i, o.cell_j, o.element_j);
}

namespace {

struct PointCloud {
  std::vector<Eigen::Vector3d> x;
  std::vector<int> element;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  std::size_t kdtree_get_point_count() const { return x.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return x[i][static_cast<Eigen::Index>(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

PointCloud cloud_of(const CellSurface& c) {
  PointCloud p;
  for_each_surface_point(*c.table, c.X, [&](int e, int, const SurfacePoint& sp, double) {
    p.x.push_back(sp.x);
    p.element.push_back(e);
    p.lo = p.lo.cwiseMin(sp.x);
    p.hi = p.hi.cwiseMax(sp.x);
  });
  return p;
}

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud>, PointCloud, 3>;

void finish(std::vector<ElementPair>& out) {
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace

std::vector<ElementPair> find_contact_pairs(const std::vector<CellSurface>& cells, double radius) {
  const int n = static_cast<int>(cells.size());
  std::vector<PointCloud> clouds;
  for (const auto& c : cells) clouds.push_back(cloud_of(c));
  // Sort and sweep along x over the bounding boxes grown by the radius.
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return clouds[a].lo.x() < clouds[b].lo.x(); });
  std::vector<ElementPair> out;
  std::vector<std::unique_ptr<Tree>> trees(n);
  for (int ia = 0; ia < n; ++ia) {
    const int a = order[ia];
    for (int ib = ia + 1; ib < n; ++ib) {
      const int b = order[ib];
      if (clouds[b].lo.x() > clouds[a].hi.x() + radius) break;  // no later box can overlap
      if (((clouds[a].lo.array() - radius) > clouds[b].hi.array()).any() ||
          ((clouds[b].lo.array() - radius) > clouds[a].hi.array()).any())
        continue;
      const int I = std::min(a, b), J = std::max(a, b);
      if (!trees[J]) {
        trees[J] = std::make_unique<Tree>(3, clouds[J], nanoflann::KDTreeSingleIndexAdaptorParams(16));
        trees[J]->buildIndex();
      }
      std::vector<std::pair<unsigned, double>> hits;
      nanoflann::SearchParams params;
      params.sorted = false;
      for (std::size_t q = 0; q < clouds[I].x.size(); ++q) {
        hits.clear();
        trees[J]->radiusSearch(clouds[I].x[q].data(), radius * radius, hits, params);
        for (const auto& [p, d2] : hits) {
          (void)d2;
          out.push_back({I, clouds[I].element[q], J, clouds[J].element[p]});
        }
      }
    }
  }
  finish(out);
  return out;
}

std::vector<ElementPair> find_contact_pairs_brute_force(const std::vector<CellSurface>& cells, double radius) {
  std::vector<PointCloud> clouds;
  for (const auto& c : cells) clouds.push_back(cloud_of(c));
  std::vector<ElementPair> out;
  for (std::size_t I = 0; I < cells.size(); ++I)
    for (std::size_t J = I + 1; J < cells.size(); ++J)
      for (std::size_t q = 0; q < clouds[I].x.size(); ++q)
        for (std::size_t p = 0; p < clouds[J].x.size(); ++p)
          if ((clouds[I].x[q] - clouds[J].x[p]).squaredNorm() <= radius * radius)
            out.push_back({static_cast<int>(I), clouds[I].element[q], static_cast<int>(J), clouds[J].element[p]});
  finish(out);
  return out;
}

}  // namespace activesurf
