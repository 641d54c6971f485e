#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "geometry/limit_positions.hpp"
#include "geometry/limit_tessellation.hpp"
#include "geometry/net_relaxation.hpp"
#include "geometry/remesh.hpp"
#include "studies/sphere_convergence.hpp"
#include "geometry/sphere_fit.hpp"
#include "geometry/star_refit.hpp"
#include "geometry/surface_integrals.hpp"
#include "mesh/loop_subdivision.hpp"
#include "subdivision/quadrature.hpp"
#include "support/test_meshes.hpp"

using namespace activesurf;

namespace {

// The unit sphere's Loop fit on the level-`level` icosphere, stretched to semi-axes `axes`.
ControlMesh ellipsoid(int level, const Eigen::Vector3d& axes) {
  ControlMesh c = make_icosphere(level);
  c.positions = axes.asDiagonal() * fit_sphere(c.mesh, c.positions, 1.0);
  return c;
}

double volume(const ControlMesh& c) { return activesurf::testing::enclosed_volume(c.mesh, c.positions); }

// Largest | |x| - 1 | over a 12-point rule on every element.
double distance_to_unit_sphere(const ControlMesh& c) {
  double d = 0;
  for_each_surface_point(BasisTable(c.mesh, triangle_rule(12)), c.positions,
                         [&](int, int, const SurfacePoint& p, double) { d = std::max(d, std::abs(p.x.norm() - 1)); });
  return d;
}

void expect_well_shaped(const ControlMesh& c, double bound) {
  EXPECT_LE(worst_aspect_ratio(c.mesh, c.positions), bound);
  const auto [low, high] = activesurf::testing::valence_range(c.mesh);
  EXPECT_GE(low, 5);  // the isotropic remeshing alone leaves some of 4 and 8
  EXPECT_LE(high, 7);
}

}  // namespace

TEST(LoopSubdivision, KeepsTheLimitSurface) {
  // The refined mesh's limit points at the old vertices and edges are the old limit surface's
  // points there (corners and edge midpoints, as the tessellation evaluates them).
  const ControlMesh coarse = ellipsoid(2, {1.3, 0.9, 0.7});
  const ControlMesh fine = loop_subdivide(coarse);
  ASSERT_EQ(fine.mesh.num_vertices(), coarse.mesh.num_vertices() + static_cast<int>(coarse.mesh.edges().size()));
  const Tessellation t = LimitTessellator(coarse.mesh).tessellate(coarse.positions);
  const Eigen::Matrix3Xd x = limit_positions(fine.mesh, fine.positions);
  double worst = 0;
  for (Eigen::Index a = 0; a < x.cols(); ++a) {
    double nearest = 1e9;
    for (const auto& p : t.vertices) nearest = std::min(nearest, (p - x.col(a)).norm());
    worst = std::max(worst, nearest);
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(Remesh, SphereGetsWellShapedTrianglesAndConvergesToItsSurface) {
  // A sphere fitted on a fine mesh (level 4, |r - 1| ~ 1e-6) remeshed at shrinking edges: the
  // distance falls at second order at least (the dense sample's facets; interpolation between
  // points on the sphere is fourth order). The meshes CGAL returns, and so the observed orders,
  // depend on the compiler's floating-point code: 4.8, 4.7, 2.2 (-march=native), 1.8, 2.9, 2.6
  // (portable). Near 1e-3 the remaining valence-7 vertices slow it (open); the last value is
  // guarded as a regression bound.
  const ControlMesh sphere = ellipsoid(4, {1, 1, 1});
  std::vector<double> h, distance;
  for (double target : {0.4, 0.28, 0.2, 0.14}) {
    const Remeshed r = remesh_limit_surface(sphere.mesh, sphere.positions, target);
    SCOPED_TRACE(target);
    expect_well_shaped(r.control, 2.5);
    EXPECT_NEAR(volume(r.control), volume(sphere), 1e-12 * volume(sphere));
    h.push_back(target);
    distance.push_back(distance_to_unit_sphere(r.control));
    std::printf("target edge %.2f: %d control vertices, worst aspect %.3f, distance %.2e\n", target,
                r.control.mesh.num_vertices(), worst_aspect_ratio(r.control.mesh, r.control.positions), distance.back());
  }
  const auto orders = observed_orders(h, distance);
  for (double order : orders) EXPECT_GT(order, 1.5);
  EXPECT_GT(observed_orders({h.front(), h.back()}, {distance.front(), distance.back()})[0], 2.0);
  EXPECT_LT(distance.back(), 1.5e-3);  // regression guard: measured 9.5e-4 (native), 1.07e-3 (portable)
}

TEST(Remesh, EllipsoidKeepsItsVolumeAndShape) {
  const ControlMesh cell = ellipsoid(3, {1.3, 0.877, 0.877});
  const Remeshed r = remesh_limit_surface(cell.mesh, cell.positions, 0.2);
  expect_well_shaped(r.control, 2.5);
  EXPECT_NEAR(volume(r.control), volume(cell), 1e-10 * volume(cell));
  EXPECT_NEAR(r.volume_scale, 1.0, 1e-3);
}

namespace {
// A cigar, a lens and a flattened egg: shapes of stretched and indented cells.
std::vector<ControlMesh> stretched_ellipsoids(int level) {
  return {ellipsoid(level, {2.6, 0.62, 0.62}), ellipsoid(level, {1.3, 1.3, 0.45}), ellipsoid(level, {1.6, 1.0, 0.5})};
}
}  // namespace

TEST(StarRefit, StretchedCellsGetTheirIcosphereBackWellShapedAtTheirVolume) {
  // Measured (aspect ratio before -> after): level 2: 3.58 -> 2.27, 2.27 -> 1.64, 2.35 -> 1.80;
  // level 3: 3.61 -> 2.08, 2.35 -> 1.41, 2.39 -> 1.52.
  for (int level : {2, 3}) {
    const ControlMesh ico = make_icosphere(level);
    for (const ControlMesh& c : stretched_ellipsoids(level)) {
      const auto r = refit_star_shaped(c.mesh, c.positions, ico);
      ASSERT_TRUE(r.has_value()) << "level " << level;
      EXPECT_EQ(r->control.mesh.triangles(), ico.mesh.triangles());
      EXPECT_LE(worst_aspect_ratio(r->control.mesh, r->control.positions), 2.5) << "level " << level;
      EXPECT_NEAR(volume(r->control) / volume(c), 1.0, 1e-12);
    }
  }
}

TEST(StarRefit, ConvergesToTheSurfaceAtSecondOrder) {
  // On an ellipsoid whose Loop fit is ~1e-5 from the exact one, the refit's distance to it
  // (its points interpolated, then scaled to the volume) falls ~4x per level: 3.2e-3 at
  // level 2, 6.9e-4 at level 3 (1.7e-4 at level 4).
  const Eigen::Vector3d axes(1.6, 1.0, 0.5);
  std::vector<double> distance;
  for (int level : {2, 3}) {
    const ControlMesh c = ellipsoid(level, axes);
    const auto r = refit_star_shaped(c.mesh, c.positions, make_icosphere(level));
    ASSERT_TRUE(r.has_value());
    double d = 0;
    for (const auto& x : LimitTessellator(r->control.mesh).tessellate(r->control.positions).vertices)
      d = std::max(d, std::abs(x.cwiseQuotient(axes).norm() - 1) * axes.minCoeff());
    distance.push_back(d);
  }
  std::printf("refit distance to the ellipsoid: %.2e (level 2), %.2e (level 3)\n", distance[0], distance[1]);
  EXPECT_GT(distance[0] / distance[1], 3.0);
  EXPECT_LT(distance[1], 1e-3);
}

TEST(StarRefit, RefusesACellThatIsNotStarShapedFromItsCentroid) {
  // A sphere whose cap is pushed through to a deep dent: rays from the centroid leave it
  // three times there.
  ControlMesh c = ellipsoid(2, {1, 1, 1});
  for (int a = 0; a < c.positions.cols(); ++a)
    if (c.positions(2, a) > 0.5) c.positions(2, a) = 1.0 - c.positions(2, a);
  EXPECT_FALSE(refit_star_shaped(c.mesh, c.positions, make_icosphere(2)).has_value());
}

TEST(NetRelaxation, RefitStretchedCellsKeepTheirConnectivityAndVolumeAndGetBetterShaped) {
  // The icosphere refit, then relaxed (always here; the remeshing event relaxes a refit only
  // where it is worse than 2.5): the relaxation improves on the rays' placement. Measured (refit -> relaxed): level 2: 2.27 -> 2.26, 1.64 -> 1.21, 1.80 -> 1.37; level 3:
  // 2.08 -> 1.87, 1.41 -> 1.22, 1.52 -> 1.29.
  for (int level : {2, 3}) {
    const ControlMesh ico = make_icosphere(level);
    for (const ControlMesh& c : stretched_ellipsoids(level)) {
      const auto refit = refit_star_shaped(c.mesh, c.positions, ico);
      ASSERT_TRUE(refit.has_value());
      const Remeshed r = relax_control_net(refit->control.mesh, refit->control.positions, 0);
      std::printf("level %d: aspect %.2f, refit %.2f -> relaxed %.2f, volume scale - 1 %.1e\n", level,
                  worst_aspect_ratio(c.mesh, c.positions), worst_aspect_ratio(ico.mesh, refit->control.positions),
                  worst_aspect_ratio(r.control.mesh, r.control.positions), r.volume_scale - 1);
      EXPECT_EQ(r.control.mesh.triangles(), ico.mesh.triangles());
      EXPECT_LE(worst_aspect_ratio(r.control.mesh, r.control.positions), 2.5) << "level " << level;
      EXPECT_LE(worst_aspect_ratio(r.control.mesh, r.control.positions), worst_aspect_ratio(ico.mesh, refit->control.positions) + 0.01);
      EXPECT_NEAR(volume(r.control) / volume(c), 1.0, 1e-12);
    }
  }
}

TEST(NetRelaxation, LeavesAWellShapedNetAsItIs) {
  const ControlMesh c = ellipsoid(2, {1.3, 1.0, 0.8});
  ASSERT_LE(worst_aspect_ratio(c.mesh, c.positions), kWellShapedAspectRatio);
  const Remeshed r = relax_control_net(c.mesh, c.positions);
  EXPECT_EQ(r.sweeps, 0);
  EXPECT_EQ(r.control.positions, c.positions);
  EXPECT_GT(relax_control_net(c.mesh, c.positions, 1.0).sweeps, 0);  // not good enough for 1.0
}

TEST(NetRelaxation, ASphereNetCrowdedTowardsAPoleIsEvenedOutOnTheSphere) {
  // The limit points slid along the unit sphere towards +z (direction u -> u + 0.6 e_z): the
  // surface stays the sphere, the net does not. Relaxed, the net is as good as a fresh
  // icosphere's nearly (measured 1.44 -> 1.24 at level 2, 1.36 -> 1.29 at level 3), and the
  // surface as close to the sphere as the crowded net's (6.6e-3 -> 5.5e-3, 4.0e-4 -> 3.9e-4).
  for (int level : {2, 3}) {
    ControlMesh c = make_icosphere(level);
    Eigen::Matrix3Xd crowded = c.positions;
    for (Eigen::Index a = 0; a < crowded.cols(); ++a) crowded.col(a) = (crowded.col(a).normalized() + Eigen::Vector3d(0, 0, 0.6)).normalized();
    c.positions = fit_sphere(c.mesh, crowded, 1.0);
    const Remeshed r = relax_control_net(c.mesh, c.positions, 0);  // always relaxed, 20 sweeps
    std::printf("level %d: aspect %.2f -> %.2f, distance to the sphere %.2e -> %.2e\n", level,
                worst_aspect_ratio(c.mesh, c.positions), worst_aspect_ratio(r.control.mesh, r.control.positions),
                distance_to_unit_sphere(c), distance_to_unit_sphere(r.control));
    EXPECT_LE(worst_aspect_ratio(r.control.mesh, r.control.positions), 1.3);
    EXPECT_LE(distance_to_unit_sphere(r.control), 1.05 * distance_to_unit_sphere(c));
    EXPECT_NEAR(volume(r.control) / volume(c), 1.0, 1e-12);
  }
}

TEST(NetRelaxation, ConvergesToTheSurface) {
  // The relaxed net of an ellipsoid's Loop fit (itself ~1e-5 from the exact one at level 3),
  // distance to the exact ellipsoid: 1.1e-2, 4.1e-4, 7.1e-6 at levels 2, 3, 4 (the vertices
  // evenly spread, so fewer at the rim of curvature radius 0.16 than the stretched net has).
  const Eigen::Vector3d axes(1.6, 1.0, 0.5);
  std::vector<double> distance;
  for (int level : {2, 3, 4}) {
    const ControlMesh c = ellipsoid(level, axes);
    const Remeshed r = relax_control_net(c.mesh, c.positions, 0);  // always relaxed, 20 sweeps
    double d = 0;
    for (const auto& x : LimitTessellator(r.control.mesh).tessellate(r.control.positions).vertices)
      d = std::max(d, std::abs(x.cwiseQuotient(axes).norm() - 1) * axes.minCoeff());
    distance.push_back(d);
  }
  std::printf("relaxed net's distance to the ellipsoid: %.2e (level 2), %.2e (level 3), %.2e (level 4)\n", distance[0], distance[1], distance[2]);
  EXPECT_GT(distance[0] / distance[1], 4.0);
  EXPECT_GT(distance[1] / distance[2], 4.0);
  EXPECT_LT(distance[1], 1e-3);
}

TEST(NetRelaxation, WorksWhereRaysFromTheCentroidDoNot) {
  // The crowded sphere net above with its cap pushed through to a dent: not star-shaped from its
  // centroid; relaxed 1.67 -> 1.30.
  ControlMesh c = make_icosphere(3);
  Eigen::Matrix3Xd crowded = c.positions;
  for (Eigen::Index a = 0; a < crowded.cols(); ++a) crowded.col(a) = (crowded.col(a).normalized() + Eigen::Vector3d(0, 0, 0.6)).normalized();
  c.positions = fit_sphere(c.mesh, crowded, 1.0);
  for (int a = 0; a < c.positions.cols(); ++a)
    if (c.positions(2, a) > 0.5) c.positions(2, a) = 1.0 - c.positions(2, a);
  ASSERT_FALSE(refit_star_shaped(c.mesh, c.positions, make_icosphere(3)).has_value());
  const Remeshed r = relax_control_net(c.mesh, c.positions, 0);  // always relaxed, 20 sweeps
  std::printf("dented: aspect %.2f -> %.2f, volume scale - 1 %.1e\n", worst_aspect_ratio(c.mesh, c.positions),
              worst_aspect_ratio(r.control.mesh, r.control.positions), r.volume_scale - 1);
  EXPECT_LE(worst_aspect_ratio(r.control.mesh, r.control.positions), 1.35);
  EXPECT_NEAR(volume(r.control) / volume(c), 1.0, 1e-12);
}
