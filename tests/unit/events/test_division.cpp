// Division geometry (paper Sec. 3.4): two daughters fill the two halves of the mother, cut
// back d/2 from the plane through its centroid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <Eigen/Geometry>
#include <numbers>

#include "events/division.hpp"
#include "geometry/limit_tessellation.hpp"
#include "geometry/remesh.hpp"
#include "geometry/net_relaxation.hpp"
#include "geometry/star_refit.hpp"
#include "geometry/sphere_fit.hpp"
#include "geometry/surface_integrals.hpp"
#include "geometry/surface_intersections.hpp"
#include "mesh/mesh_quality.hpp"
#include "subdivision/quadrature.hpp"
#include "support/test_meshes.hpp"

using namespace activesurf;

namespace {

struct Divided {
  double volume[2], mother_volume, cross_section, max_I[2], gap;
  bool intersect;
};

// A sphere of radius 1 (level `level`), centre (0.2, -0.1, 0.3), divided across `normal`.
Divided divide_sphere(int level, const Eigen::Vector3d& normal, double d) {
  const ControlMesh ico = make_icosphere(level);
  const Eigen::Vector3d centre(0.2, -0.1, 0.3);
  const Eigen::Matrix3Xd X = fit_sphere(ico.mesh, ico.positions, 1.0, centre);
  const BasisTable table(ico.mesh, triangle_rule(6));
  const DivisionShapes s = divide_shape(LimitTessellator(ico.mesh).tessellate(X), normal, d, ico);
  Divided out{};
  out.mother_volume = measure_surface(table, X).volume;
  out.cross_section = s.cross_section;
  const LimitTessellator tessellator(ico.mesh);
  std::vector<Tessellation> surfaces;
  for (int k = 0; k < 2; ++k) {
    out.volume[k] = measure_surface(table, s.daughters[k]).volume;
    out.max_I[k] = mesh_quality(ico.mesh, s.daughters[k]).max_I;
    surfaces.push_back(tessellator.tessellate(s.daughters[k]));
  }
  out.intersect = !find_surface_intersections(surfaces).empty();
  out.gap = 1e9;
  for (const auto& a : surfaces[0].vertices)
    for (const auto& b : surfaces[1].vertices) out.gap = std::min(out.gap, (a - b).norm());
  EXPECT_LT((s.centroid - centre).norm(), 1e-3);
  return out;
}

}  // namespace

// Each half of a unit ball cut back d/2 is a cap of height 1 - d/2; the two together lose the
// slab of thickness d, ~ cross-section x d.
TEST(Division, DaughtersConserveTheVolumeUpToTheSlabAndConvergeUnderRefinement) {
  const Eigen::Vector3d normal(0.3, 0.5, 0.8);
  const double d = 0.05, h = 1 - d / 2, cap = std::numbers::pi * h * h * (3 - h) / 3;
  double previous = 1, previous_slab = 1;
  for (int level : {2, 3}) {
    const Divided r = divide_sphere(level, normal, d);
    const double lost = r.mother_volume - r.volume[0] - r.volume[1];
    const double error = std::max(std::abs(r.volume[0] / cap - 1), std::abs(r.volume[1] / cap - 1));
    std::printf("level %d: daughters %.4f %.4f (cap %.4f, error %.2e), lost %.4f vs section x d %.4f, "
                "section %.4f (pi %.4f), max I %.2f %.2f, gap %.4f\n",
                level, r.volume[0], r.volume[1], cap, error, lost, r.cross_section * d, r.cross_section,
                std::numbers::pi, r.max_I[0], r.max_I[1], r.gap);
    EXPECT_NEAR(r.cross_section / std::numbers::pi, 1.0, 0.01);
    EXPECT_LT(error, level == 2 ? 0.02 : 0.005);
    EXPECT_LT(error, previous);
    previous = error;
    // What the division loses is the slab between the daughters, up to the daughters'
    // discretisation error (measured 27 % at level 2, 7 % at level 3).
    const double slab_error = std::abs(lost / (r.cross_section * d) - 1);
    EXPECT_LT(slab_error, level == 2 ? 0.35 : 0.1);
    if (level == 3) {
      EXPECT_LT(slab_error, previous_slab);
    }
    previous_slab = slab_error;
    EXPECT_FALSE(r.intersect);
    EXPECT_GT(r.gap, 0.5 * d);
    // Regression guard (measured 10.5 / 10.4, equilateral 6; rays at uniform angles onto the
    // cut, before the equal-area placement and the smoothing, gave 18.2 / 15.3).
    EXPECT_LT(std::max(r.max_I[0], r.max_I[1]), 11.0);
  }
}

// Hertwig's rule: for a rotated ellipsoid with semi-axes (1.5, 1, 0.8) (second moments
// V a_i^2 / 5) the normal is the rotated first axis; for an oblate one (1.2, 1.2, 0.7) it is
// perpendicular to the short axis, along the draw's component there; a sphere keeps the draw.
TEST(Division, HertwigNormalOfElongatedOblateAndRoundCells) {
  const ControlMesh ico = make_icosphere(3);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3Xd sphere = fit_sphere(ico.mesh, ico.positions, 1.0, Eigen::Vector3d::Zero());
  auto ellipsoid = [&](const Eigen::Vector3d& axes) -> Eigen::Matrix3Xd {
    return ((R * axes.asDiagonal()) * sphere).colwise() + Eigen::Vector3d(0.3, -0.2, 0.1);
  };
  const Eigen::Vector3d draw = Eigen::Vector3d(0.2, -0.5, 0.7).normalized();
  const LimitTessellator tessellator(ico.mesh);
  EXPECT_GT(std::abs(hertwig_normal(tessellator.tessellate(ellipsoid({1.5, 1.0, 0.8})), draw).dot(R.col(0))), 0.9999);
  const Eigen::Vector3d oblate = hertwig_normal(tessellator.tessellate(ellipsoid({1.2, 1.2, 0.7})), draw);
  const Eigen::Vector3d expected = (draw - draw.dot(R.col(2)) * R.col(2)).normalized();
  EXPECT_GT(std::abs(oblate.dot(expected)), 0.9999);
  EXPECT_LT(std::abs(oblate.dot(R.col(2))), 1e-4);
  EXPECT_EQ(hertwig_normal(tessellator.tessellate(sphere), draw), draw);
}

TEST(Division, RemeshedDaughterKeepsTheQualityBoundsAndItsVolume) {
  // A daughter's half-shape (a cut cell with a tightly rounded rim), fitted on an icosphere as
  // the division builds it, remeshed at a level-3 edge of the unit mother. Its control net is
  // not better than the division's (measured: aspect 2.01 -> 2.19, max I 9.4 -> 10.7): the
  // control points stand off the surface at the rim, whose curvature the uniform target edge
  // does not resolve. Bounds of issue 19 checked: aspect <= 2.5, valences 5..7, volume kept.
  const ControlMesh ico = make_icosphere(3);
  const Eigen::Matrix3Xd X = fit_sphere(ico.mesh, ico.positions, 1.0);
  const DivisionShapes s =
      divide_shape(LimitTessellator(ico.mesh).tessellate(X), Eigen::Vector3d(0.3, -0.5, 0.8).normalized(), 0.1, ico);
  const Remeshed r = remesh_limit_surface(ico.mesh, s.daughters[0], 0.13);
  const double after = worst_aspect_ratio(r.control.mesh, r.control.positions);
  std::printf("daughter: worst aspect ratio %.2f as divided, %.2f remeshed; max I %.2f, %.2f\n",
              worst_aspect_ratio(ico.mesh, s.daughters[0]), after,
              mesh_quality(ico.mesh, s.daughters[0]).max_I, mesh_quality(r.control.mesh, r.control.positions).max_I);
  EXPECT_LE(after, 2.5);
  const auto [low, high] = activesurf::testing::valence_range(r.control.mesh);
  EXPECT_GE(low, 5);
  EXPECT_LE(high, 7);
  const double old_volume = activesurf::testing::enclosed_volume(ico.mesh, s.daughters[0]);
  EXPECT_NEAR(activesurf::testing::enclosed_volume(r.control.mesh, r.control.positions), old_volume, 1e-12 * old_volume);
}

TEST(Division, AWedgeDaughterRemeshedOnHerIcosphereKeepsTheBoundsAndHerVolume) {
  // The daughter of a mother flattened by a contact, cut at 17 degrees to it: a wedge with a
  // sharp edge. The remeshing event's rule for a star-shaped cell (her own icosphere refitted,
  // then relaxed where it is worse than 2.5) keeps the bounds of issue 19. Measured (as
  // divided, refit, relaxed): level 2: 1.61, 2.33, 2.33; level 3: 2.35, 2.46, 2.46.
  for (int level : {2, 3}) {
    const ControlMesh ico = make_icosphere(level);
    const Eigen::Matrix3Xd flat = Eigen::Vector3d(1.2, 1.2, 0.7).asDiagonal() * fit_sphere(ico.mesh, ico.positions, 1.0);
    const DivisionShapes s =
        divide_shape(LimitTessellator(ico.mesh).tessellate(flat), Eigen::Vector3d(0.3, 0, 1).normalized(), 0.23, ico);
    EXPECT_LE(worst_aspect_ratio(ico.mesh, s.daughters[0]), 2.5) << "level " << level;
    const auto r = refit_star_shaped(ico.mesh, s.daughters[0], ico);
    ASSERT_TRUE(r.has_value()) << "level " << level;
    const Remeshed relaxed = relax_control_net(ico.mesh, r->control.positions);
    std::printf("level %d: aspect %.2f as divided, %.2f refit, %.2f relaxed\n", level, worst_aspect_ratio(ico.mesh, s.daughters[0]),
                worst_aspect_ratio(ico.mesh, r->control.positions), worst_aspect_ratio(ico.mesh, relaxed.control.positions));
    EXPECT_LE(worst_aspect_ratio(ico.mesh, relaxed.control.positions), 2.5) << "level " << level;
    const double old_volume = activesurf::testing::enclosed_volume(ico.mesh, s.daughters[0]);
    EXPECT_NEAR(activesurf::testing::enclosed_volume(ico.mesh, relaxed.control.positions), old_volume, 1e-12 * old_volume);
  }
}

TEST(Division, DaughtersOfAMotherIndentedByHerNeighboursAreWellShaped) {
  // A mother dented by three neighbouring balls (unit radius, centres 1.6 from hers): the
  // halves are not convex, and rays from one inner point meet the dents' walls at grazing
  // angles. Relaxed along their own surfaces the daughters' nets keep the bound of issue 19.
  // Measured (the rays' nets -> relaxed): level 2: 4.16 -> 1.51, 3.58 -> 1.69; level 3: 5.68 ->
  // 2.12, 7.39 -> 1.75.
  for (int level : {2, 3}) {
    const ControlMesh ico = make_icosphere(level);
    Eigen::Matrix3Xd points = ico.positions.colwise().normalized();
    const Eigen::Vector3d neighbours[] = {{1.6, 0, 0}, {0, 1.6, 0}, {-0.8, -0.8, 1.1}};
    for (Eigen::Index a = 0; a < points.cols(); ++a)
      for (const Eigen::Vector3d& c : neighbours)
        if ((points.col(a) - c).norm() < 1) points.col(a) = c + (points.col(a) - c).normalized();
    const Eigen::Matrix3Xd mother = fit_limit_points(ico.mesh, points);
    const Tessellation surface = LimitTessellator(ico.mesh).tessellate(mother);
    const Eigen::Vector3d normal = Eigen::Vector3d(1, 1, 0.3).normalized();
    const DivisionShapes s = divide_shape(surface, normal, 0.1, ico);
    for (int k = 0; k < 2; ++k) {
      std::printf("level %d daughter %d: aspect %.2f\n", level, k, worst_aspect_ratio(ico.mesh, s.daughters[k]));
      EXPECT_LE(worst_aspect_ratio(ico.mesh, s.daughters[k]), kWellShapedAspectRatio) << "level " << level;
    }
  }
}
