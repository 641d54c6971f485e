// The limit-surface tessellation (on the surface, watertight, second-order area) and the
// intersection detector: constructed crossings are found, separated surfaces are clean,
// and the spatial hash finds exactly what testing all triangle pairs finds.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <numbers>

#include "geometry/sphere_fit.hpp"
#include "geometry/surface_intersections.hpp"
#include "geometry/tessellation_queries.hpp"
#include "mesh/icosphere.hpp"

using namespace activesurf;

namespace {

double tessellation_area(const Tessellation& t) {
  double a = 0;
  for (const auto& tri : t.triangles)
    a += 0.5 * (t.vertices[tri[1]] - t.vertices[tri[0]]).cross(t.vertices[tri[2]] - t.vertices[tri[0]]).norm();
  return a;
}

std::size_t count_all_pairs(const std::vector<Tessellation>& cells) {
  std::size_t n = 0;
  for (std::size_t a = 0; a < cells.size(); ++a)
    for (std::size_t b = a; b < cells.size(); ++b)
      for (std::size_t i = 0; i < cells[a].triangles.size(); ++i)
        for (std::size_t j = (a == b ? i + 1 : 0); j < cells[b].triangles.size(); ++j) {
          const auto &ta = cells[a].triangles[i], &tb = cells[b].triangles[j];
          if (a == b && (std::find(tb.begin(), tb.end(), ta[0]) != tb.end() ||
                         std::find(tb.begin(), tb.end(), ta[1]) != tb.end() ||
                         std::find(tb.begin(), tb.end(), ta[2]) != tb.end()))
            continue;
          const auto &va = cells[a].vertices, &vb = cells[b].vertices;
          n += triangles_cross({va[ta[0]], va[ta[1]], va[ta[2]]}, {vb[tb[0]], vb[tb[1]], vb[tb[2]]});
        }
  return n;
}

}  // namespace

TEST(TrianglesCross, CrossingSeparatedAndPiercingPairs) {
  using T = std::array<Eigen::Vector3d, 3>;
  const T a{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)};
  const T pierce{Eigen::Vector3d(0.2, 0.2, -1), Eigen::Vector3d(0.3, 0.2, 1), Eigen::Vector3d(0.2, 0.3, 1)};
  const T above{Eigen::Vector3d(0.2, 0.2, 0.1), Eigen::Vector3d(0.3, 0.2, 1), Eigen::Vector3d(0.2, 0.3, 1)};
  const T beside{Eigen::Vector3d(1.2, 0.2, -1), Eigen::Vector3d(1.3, 0.2, 1), Eigen::Vector3d(1.2, 0.3, 1)};
  EXPECT_TRUE(triangles_cross(a, pierce));
  EXPECT_TRUE(triangles_cross(pierce, a));
  EXPECT_FALSE(triangles_cross(a, above));
  EXPECT_FALSE(triangles_cross(a, beside));
}

TEST(LimitTessellation, OnTheSurfaceWatertightAndSecondOrderInArea) {
  std::vector<double> err;
  for (int level : {2, 3, 4}) {
    const ControlMesh ico = make_icosphere(level);
    const Eigen::Matrix3Xd X = fit_sphere(ico.mesh, ico.positions, 1.0);
    const Tessellation t = LimitTessellator(ico.mesh).tessellate(X);
    EXPECT_EQ(t.triangles.size(), 4 * ico.mesh.triangles().size());
    double radial = 0;
    for (const auto& v : t.vertices) radial = std::max(radial, std::abs(v.norm() - 1));
    EXPECT_LT(radial, 2e-3) << "level " << level;  // vertices are limit points of a near-sphere
    // Watertight and consistently oriented: every directed edge appears once, its reverse once.
    std::map<std::pair<int, int>, int> directed;
    for (const auto& tri : t.triangles)
      for (int k = 0; k < 3; ++k) ++directed[{tri[k], tri[(k + 1) % 3]}];
    for (const auto& [e, n] : directed) {
      EXPECT_EQ(n, 1);
      EXPECT_EQ(directed.count({e.second, e.first}), 1u);
    }
    err.push_back(std::abs(tessellation_area(t) / (4 * std::numbers::pi) - 1));
  }
  EXPECT_GT(std::log2(err[0] / err[1]), 1.8);
  EXPECT_GT(std::log2(err[1] / err[2]), 1.8);
}

TEST(SurfaceIntersections, FindsOverlappingCellsAndAConstructedSelfIntersectionOnly) {
  const ControlMesh ico = make_icosphere(2);
  const LimitTessellator tess(ico.mesh);
  const Eigen::Matrix3Xd A = fit_sphere(ico.mesh, ico.positions, 1.0);
  auto shifted = [&](double dx) { return tess.tessellate(fit_sphere(ico.mesh, ico.positions, 1.0, Eigen::Vector3d(dx, 0.1, 0))); };
  // Two spheres 0.05 apart: clean; 0.05 overlapping: found, between cells 0 and 1.
  EXPECT_TRUE(find_surface_intersections({tess.tessellate(A), shifted(2.05)}).empty());
  const auto hit = find_surface_intersections({tess.tessellate(A), shifted(1.95)});
  ASSERT_FALSE(hit.empty());
  EXPECT_EQ(hit[0].cell_a + hit[0].cell_b, 1);
  // A cap folded through the opposite side of the same cell: a self-intersection.
  Eigen::Matrix3Xd folded = A;
  for (int a = 0; a < folded.cols(); ++a)
    if (folded(0, a) > 0.2) folded(0, a) = 0.2 - 3 * (folded(0, a) - 0.2);
  const auto self = find_surface_intersections({tess.tessellate(folded)});
  ASSERT_FALSE(self.empty());
  EXPECT_EQ(self[0].cell_a, 0);
  EXPECT_EQ(self[0].cell_b, 0);
  // The spatial hash misses nothing: the same count as testing every triangle pair.
  const std::vector<Tessellation> pair{tess.tessellate(A), shifted(1.95)};
  EXPECT_EQ(find_surface_intersections(pair, 1u << 30).size(), count_all_pairs(pair));
  EXPECT_EQ(find_surface_intersections({tess.tessellate(folded)}, 1u << 30).size(),
            count_all_pairs({tess.tessellate(folded)}));
}

// A search restricted to the pairs involving flagged cells finds exactly those: three
// spheres in a row, each overlapping the next; flagging the last keeps (1, 2), drops (0, 1).
TEST(SurfaceIntersections, ARestrictedSearchDecidesOnlyPairsWithAFlaggedCell) {
  const ControlMesh ico = make_icosphere(2);
  const LimitTessellator tess(ico.mesh);
  auto at = [&](double x) { return tess.tessellate(fit_sphere(ico.mesh, ico.positions, 1.0, Eigen::Vector3d(x, 0.1, 0))); };
  const std::vector<Tessellation> row{at(0), at(1.9), at(3.8)};
  const std::size_t every = 1u << 30;
  const auto all = find_surface_intersections(row, every);
  const auto last = find_surface_intersections(row, every, {0, 0, 1});
  ASSERT_FALSE(last.empty());
  std::size_t with_last = 0;
  for (const auto& h : all) with_last += h.cell_a == 2 || h.cell_b == 2;
  EXPECT_EQ(last.size(), with_last);
  EXPECT_LT(last.size(), all.size());
  for (const auto& h : last) EXPECT_TRUE(h.cell_a == 2 || h.cell_b == 2);
}

// A ray from inside a closed surface through one of its vertices or edges leaves it there:
// round-off in the barycentric coordinates (0 or 1 exactly at a vertex or an edge) must not
// let it slip between the triangles that share them. The octahedron is turned at random, so
// those coordinates carry round-off; before the triangles were widened some of these rays
// found no triangle (a division along an axis then failed).
TEST(RayHit, RaysThroughVerticesAndEdgesOfATurnedOctahedronHitIt) {
  const std::vector<Eigen::Vector3d> corners = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const std::vector<Triangle> faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  std::mt19937 gen(8);
  std::normal_distribution<double> normal;
  int rays = 0, missed = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(normal(gen), normal(gen), normal(gen), normal(gen)).normalized();
    const Eigen::Vector3d o(0.1 * normal(gen), 0.1 * normal(gen), 0.1 * normal(gen));
    Tessellation s;
    for (const auto& c : corners) s.vertices.push_back(o + q * c);
    s.triangles = faces;
    std::vector<Eigen::Vector3d> targets = s.vertices;  // through every vertex ...
    for (const auto& f : faces)                          // ... and every edge's midpoint
      for (int k = 0; k < 3; ++k) targets.push_back((s.vertices[f[k]] + s.vertices[f[(k + 1) % 3]]) / 2);
    for (const auto& p : targets) {
      const double d = ray_hit(s, o, (p - o).normalized());
      ++rays;
      if (!(std::abs(d - (p - o).norm()) < 1e-9)) ++missed;
    }
  }
  EXPECT_EQ(missed, 0) << "of " << rays << " rays";
}
