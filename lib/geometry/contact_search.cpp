#include "geometry/contact_search.hpp"

#include <algorithm>
#include <memory>
#include <tuple>

#include "geometry/element_balls.hpp"

namespace activesurf {
using namespace contact_detail;

bool ElementPair::operator<(const ElementPair& o) const {
  return std::tie(cell_i, element_i, cell_j, element_j) < std::tie(o.cell_i, o.element_i, o.cell_j, o.element_j);
}

namespace {

void finish(std::vector<ElementPair>& out) {
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace

std::vector<ElementPair> find_contact_pairs(const std::vector<CellSurface>& cells, double radius) {
  const int n = static_cast<int>(cells.size());
  std::vector<PointCloud> clouds;
  for (const auto& c : cells) clouds.push_back(cloud_of(*c.table, c.X));
  // Sort and sweep along x over the bounding boxes grown by the radius.
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return clouds[a].lo.x() < clouds[b].lo.x(); });
  std::vector<ElementPair> out;
  std::vector<ElementBalls> balls(n);
  std::vector<std::unique_ptr<Tree>> trees(n);
  auto ball_of = [&](int c) -> const ElementBalls& {
    if (balls[c].x.empty()) balls[c] = balls_of(clouds[c]);
    return balls[c];
  };
  for (int ia = 0; ia < n; ++ia) {
    const int a = order[ia];
    for (int ib = ia + 1; ib < n; ++ib) {
      const int b = order[ib];
      if (clouds[b].lo.x() > clouds[a].hi.x() + radius) break;  // no later box can overlap
      if (((clouds[a].lo.array() - radius) > clouds[b].hi.array()).any() ||
          ((clouds[b].lo.array() - radius) > clouds[a].hi.array()).any())
        continue;
      const int I = std::min(a, b), J = std::max(a, b);
      const ElementBalls &BI = ball_of(I), &BJ = ball_of(J);
      if (!trees[J]) {
        trees[J] = std::make_unique<Tree>(3, balls[J], nanoflann::KDTreeSingleIndexAdaptorParams(16));
        trees[J]->buildIndex();
      }
      // Element balls first (a superset), then the exact point criterion.
      std::vector<std::pair<unsigned, double>> hits;
      nanoflann::SearchParams params;
      params.sorted = false;
      for (std::size_t e = 0; e < BI.x.size(); ++e) {
        const double reach = radius + BI.radius[e] + BJ.max_radius;
        hits.clear();
        trees[J]->radiusSearch(BI.x[e].data(), reach * reach, hits, params);
        for (const auto& [f, d2] : hits) {
          const double r = radius + BI.radius[e] + BJ.radius[f];
          if (d2 > r * r) continue;
          if (elements_within(clouds[I], BI, static_cast<int>(e), clouds[J], BJ, static_cast<int>(f), radius))
            out.push_back({I, clouds[I].element[BI.first_point[e]], J, clouds[J].element[BJ.first_point[f]]});
        }
      }
    }
  }
  finish(out);
  return out;
}

std::vector<ElementPair> find_contact_pairs_brute_force(const std::vector<CellSurface>& cells, double radius) {
  std::vector<PointCloud> clouds;
  for (const auto& c : cells) clouds.push_back(cloud_of(*c.table, c.X));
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
