#include "geometry/self_contact_search.hpp"

#include <algorithm>
#include <limits>
#include <queue>

#include "geometry/element_balls.hpp"

namespace activesurf {
using namespace contact_detail;

namespace {

// Which candidate pairs of one element are far enough apart along the surface to be
// self-contacts.
class SelfExclusion {
 public:
  SelfExclusion(const TriangleMesh& mesh, const ElementBalls& balls, double exclusion)
      : balls_(balls), exclusion_(exclusion), distance_(balls.x.size(), kFar), adjacent_(balls.x.size()) {
    // Elements sharing a vertex are adjacent, not only those sharing an edge: the graph of
    // edge neighbours zig-zags (its paths are up to ~1.5 times the distance), this one's
    // twelve directions keep them within a few per cent.
    for (int t = 0; t < mesh.num_triangles(); ++t) {
      auto& list = adjacent_[t];
      for (int v : mesh.triangle(t))
        for (int u : mesh.vertex_triangles(v))
          if (u != t) list.push_back(u);
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
  }

  // Prepares the tests of pairs (e, f) for one e; then kept(f) for each candidate f.
  void start(int e) {
    e_ = e;
    for (int g : reached_) distance_[g] = kFar;
    reached_.clear();
    // Distances from e along the element graph, as far as any pair could be excluded.
    const double reach = exclusion_ + balls_.radius[e] + balls_.max_radius;
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    distance_[e] = 0;
    reached_.push_back(e);
    queue.push({0.0, e});
    while (!queue.empty()) {
      const auto [d, g] = queue.top();
      queue.pop();
      if (d > distance_[g]) continue;
      for (int h : adjacent_[g]) {
        const double dh = d + (balls_.x[g] - balls_.x[h]).norm();
        if (dh >= reach || dh >= distance_[h]) continue;
        if (distance_[h] == kFar) reached_.push_back(h);
        distance_[h] = dh;
        queue.push({dh, h});
      }
    }
  }

  bool kept(int f) const {
    return distance_[f] - balls_.radius[e_] - balls_.radius[f] >= exclusion_;
  }

 private:
  static constexpr double kFar = std::numeric_limits<double>::infinity();
  const ElementBalls& balls_;
  double exclusion_;
  std::vector<double> distance_;
  std::vector<int> reached_;
  std::vector<std::vector<int>> adjacent_;
  int e_ = -1;
};

}  // namespace

std::vector<ElementPair> find_self_contact_pairs(int cell, const CellSurface& surface, const TriangleMesh& mesh,
                                                 double radius, double geodesic_exclusion) {
  const PointCloud cloud = cloud_of(*surface.table, surface.X);
  const ElementBalls balls = balls_of(cloud);
  SelfExclusion exclusion(mesh, balls, geodesic_exclusion);
  Tree tree(3, balls, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  std::vector<ElementPair> out;
  std::vector<std::pair<unsigned, double>> hits;
  std::vector<int> near;
  nanoflann::SearchParams params;
  params.sorted = false;
  for (int e = 0; e < static_cast<int>(balls.x.size()); ++e) {
    const double reach = radius + balls.radius[e] + balls.max_radius;
    hits.clear();
    tree.radiusSearch(balls.x[e].data(), reach * reach, hits, params);
    near.clear();
    for (const auto& [f, d2] : hits) {
      const double r = radius + balls.radius[e] + balls.radius[f];
      if (static_cast<int>(f) > e && d2 <= r * r && elements_within(cloud, balls, e, cloud, balls, f, radius))
        near.push_back(static_cast<int>(f));
    }
    if (near.empty()) continue;
    exclusion.start(e);
    for (int f : near)
      if (exclusion.kept(f)) out.push_back({cell, e, cell, f});  // ball index = element index
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<ElementPair> find_self_contact_pairs_brute_force(int cell, const CellSurface& surface,
                                                             const TriangleMesh& mesh, double radius,
                                                             double geodesic_exclusion) {
  const PointCloud cloud = cloud_of(*surface.table, surface.X);
  const ElementBalls balls = balls_of(cloud);
  SelfExclusion exclusion(mesh, balls, geodesic_exclusion);
  std::vector<ElementPair> out;
  const int n = static_cast<int>(balls.x.size());
  for (int e = 0; e < n; ++e) {
    exclusion.start(e);
    for (int f = e + 1; f < n; ++f) {
      bool within = false;
      for (int i = balls.first_point[e]; i < balls.first_point[e + 1] && !within; ++i)
        for (int j = balls.first_point[f]; j < balls.first_point[f + 1] && !within; ++j)
          within = (cloud.x[i] - cloud.x[j]).squaredNorm() <= radius * radius;
      if (within && exclusion.kept(f)) out.push_back({cell, e, cell, f});
    }
  }
  return out;
}

}  // namespace activesurf
