#include "geometry/surface_intersections.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace activesurf {
namespace {

using Tri = std::array<Eigen::Vector3d, 3>;

// Moller-Trumbore: does the closed segment p0-p1 meet the closed triangle t?
bool segment_meets_triangle(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Tri& t) {
  const Eigen::Vector3d d = p1 - p0, e1 = t[1] - t[0], e2 = t[2] - t[0];
  const Eigen::Vector3d p = d.cross(e2);
  const double det = e1.dot(p);
  const double scale = d.norm() * e1.norm() * e2.norm();
  if (std::abs(det) <= 1e-14 * scale) return false;  // parallel or coplanar
  const Eigen::Vector3d s = p0 - t[0];
  const double u = s.dot(p) / det;
  if (u < 0 || u > 1) return false;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0 || u + v > 1) return false;
  const double r = e2.dot(q) / det;
  return r >= 0 && r <= 1;
}

struct Box {
  Eigen::Vector3d lo, hi;
};

Box box_of(const Tri& t) {
  return {t[0].cwiseMin(t[1]).cwiseMin(t[2]), t[0].cwiseMax(t[1]).cwiseMax(t[2])};
}

}  // namespace

bool triangles_cross(const Tri& a, const Tri& b) {
  for (int k = 0; k < 3; ++k)
    if (segment_meets_triangle(a[k], a[(k + 1) % 3], b) || segment_meets_triangle(b[k], b[(k + 1) % 3], a))
      return true;
  return false;
}

std::vector<SurfaceIntersection> find_surface_intersections(const std::vector<Tessellation>& cells,
                                                            std::size_t max_reported,
                                                            const std::vector<char>& involving) {
  struct Item {
    int cell, triangle;
    Box box;
  };
  std::vector<Item> items;
  double size = 0;
  for (int c = 0; c < static_cast<int>(cells.size()); ++c)
    for (int t = 0; t < static_cast<int>(cells[c].triangles.size()); ++t) {
      const auto& v = cells[c].vertices;
      const auto& tri = cells[c].triangles[t];
      const Box b = box_of({v[tri[0]], v[tri[1]], v[tri[2]]});
      size = std::max(size, (b.hi - b.lo).maxCoeff());
      items.push_back({c, t, b});
    }
  std::vector<SurfaceIntersection> out;
  if (items.empty() || !(size > 0)) return out;
  auto key = [&](const Eigen::Vector3d& x) {
    const auto i = (x / size).array().floor().cast<std::int64_t>();
    return ((i[0] & 0x1FFFFF) << 42) | ((i[1] & 0x1FFFFF) << 21) | (i[2] & 0x1FFFFF);
  };
  std::unordered_map<std::int64_t, std::vector<int>> grid;
  for (int k = 0; k < static_cast<int>(items.size()); ++k) {
    const auto lo = (items[k].box.lo / size).array().floor(), hi = (items[k].box.hi / size).array().floor();
    for (double x = lo[0]; x <= hi[0]; ++x)
      for (double y = lo[1]; y <= hi[1]; ++y)
        for (double z = lo[2]; z <= hi[2]; ++z) grid[key(Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5) * size)].push_back(k);
  }
  auto corners = [&](const Item& it) {
    const auto& v = cells[it.cell].vertices;
    const auto& t = cells[it.cell].triangles[it.triangle];
    return Tri{v[t[0]], v[t[1]], v[t[2]]};
  };
  for (const auto& [bucket, members] : grid)
    for (std::size_t i = 0; i < members.size(); ++i)
      for (std::size_t j = i + 1; j < members.size(); ++j) {
        const Item &a = items[members[i]], &b = items[members[j]];
        if (!involving.empty() && !involving[a.cell] && !involving[b.cell]) continue;
        const Eigen::Vector3d lo = a.box.lo.cwiseMax(b.box.lo), hi = a.box.hi.cwiseMin(b.box.hi);
        if ((lo.array() > hi.array()).any()) continue;
        if (key(lo) != bucket) continue;  // each pair is decided in one bucket only
        if (a.cell == b.cell) {
          const auto &ta = cells[a.cell].triangles[a.triangle], &tb = cells[b.cell].triangles[b.triangle];
          bool shared = false;
          for (int p : ta) shared = shared || std::find(tb.begin(), tb.end(), p) != tb.end();
          if (shared) continue;
        }
        if (!triangles_cross(corners(a), corners(b))) continue;
        out.push_back({a.cell, a.triangle, b.cell, b.triangle});
        if (out.size() >= max_reported) return out;
      }
  return out;
}

std::set<ElementCrossing> crossing_elements(const std::vector<Tessellation>& cells, std::size_t max_reported,
                                            const std::vector<char>& involving) {
  std::set<ElementCrossing> pairs;
  for (const auto& h : find_surface_intersections(cells, max_reported, involving)) {
    ElementCrossing p{h.cell_a, h.triangle_a / 4, h.cell_b, h.triangle_b / 4};
    if (std::make_pair(p[2], p[3]) < std::make_pair(p[0], p[1])) p = {p[2], p[3], p[0], p[1]};
    pairs.insert(p);
  }
  return pairs;
}

}  // namespace activesurf
