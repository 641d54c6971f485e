#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>

#include "geometry/limit_positions.hpp"
#include "subdivision/loop_patch.hpp"
#include "geometry/surface_integrals.hpp"
#include "mesh/icosphere.hpp"
#include "support/test_meshes.hpp"

using namespace activesurf;

TEST(SurfacePoint, SphereHasOutwardNormalPositiveCurvatureAndConsistentTensors) {
  const ControlMesh ico = make_icosphere(3);
  const Eigen::Matrix3Xd X = fit_sphere(ico.mesh, ico.positions, 2.0);
  const BasisTable table(ico.mesh, triangle_rule(6));
  for_each_surface_point(table, X, [&](int, int, const SurfacePoint& p, double) {
    EXPECT_GT(p.n.dot(p.x), 0.99 * p.x.norm());
    EXPECT_NEAR(p.H, 1.0, 0.02);  // 2 / R; the largest errors sit next to valence-5 vertices
    EXPECT_LT((p.g * p.ginv - Eigen::Matrix2d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(p.n.dot(p.e1), 0.0, 1e-14);
    EXPECT_NEAR(p.jacobian, p.e1.cross(p.e2).norm(), 1e-14);
    // On a sphere C_ij = g_ij / R.
    EXPECT_LT((p.C - p.g / 2.0).norm(), 0.02 * p.g.norm() / 2.0);
  });
}

TEST(SurfacePoint, AffineMapOfControlPointsMapsTheLimitSurface) {
  const ControlMesh ico = make_icosphere(2);
  const Eigen::Matrix3Xd X = activesurf::testing::perturbed_sphere(ico, 0.05);
  Eigen::Matrix3d A;
  A << 1.2, 0.3, -0.1,  //
      0.0, 0.8, 0.4,    //
      0.2, -0.3, 1.5;
  const Eigen::Vector3d b(0.5, -2.0, 1.0);
  const Eigen::Matrix3Xd Y = (A * X).colwise() + b;
  const BasisTable table(ico.mesh, triangle_rule(12));
  for (int e = 0; e < table.num_elements(); ++e)
    for (int q = 0; q < table.num_points(); ++q) {
      const SurfacePoint p = evaluate_surface_point(table, e, q, X);
      const SurfacePoint r = evaluate_surface_point(table, e, q, Y);
      EXPECT_LT((r.x - (A * p.x + b)).norm(), 1e-13);
      EXPECT_LT((r.e1 - A * p.e1).norm(), 1e-12);
      EXPECT_LT((r.e2 - A * p.e2).norm(), 1e-12);
      EXPECT_LT((r.e12 - A * p.e12).norm(), 1e-11);
    }
  // The enclosed volume scales with det A, up to the quadrature error of (1/3) int X.n dS
  // (the integrand is a degree-8 polynomial on regular patches, the rule has degree 6).
  const double v0 = measure_surface(table, X).volume, v1 = measure_surface(table, Y).volume;
  EXPECT_NEAR(v1 / v0, A.determinant(), 1e-5);
}

TEST(SurfaceMeasures, TranslationMovesTheCentroidAndKeepsAreaAndVolume) {
  const ControlMesh ico = make_icosphere(2);
  const Eigen::Matrix3Xd X = activesurf::testing::perturbed_sphere(ico, 0.05);
  const Eigen::Vector3d shift(3, -1, 2);
  const BasisTable table(ico.mesh, triangle_rule(12));
  const auto m0 = measure_surface(table, X);
  const auto m1 = measure_surface(table, X.colwise() + shift);
  EXPECT_NEAR(m1.area, m0.area, 1e-12);
  // Translation adds shift . int n dS / 3, zero only up to the quadrature error of the
  // irregular patches (piecewise polynomial: no rule is exact on them).
  EXPECT_NEAR(m1.volume, m0.volume, 1e-5 * m0.volume);
  EXPECT_LT((m1.centroid - m0.centroid - shift).norm(), 1e-12);
}

TEST(LimitPositions, FittedSphereInterpolatesItsTargets) {
  const ControlMesh ico = make_icosphere(3);
  const Eigen::Vector3d c(1, 2, 3);
  const Eigen::Matrix3Xd X = fit_sphere(ico.mesh, ico.positions, 1.5, c);
  const Eigen::Matrix3Xd L = limit_positions(ico.mesh, X);
  for (int a = 0; a < ico.mesh.num_vertices(); ++a)
    EXPECT_NEAR((L.col(a) - c).norm(), 1.5, 1e-12);
  // The control points themselves lie outside: the limit surface shrinks the control mesh.
  EXPECT_GT((X.col(0) - c).norm(), 1.5);
}

TEST(LimitPositions, MaskMatchesTheSurfaceEvaluatedNextToTheVertex) {
  // Independent check of the mask: the table's surface point nearest to a vertex
  // converges to the mask's limit position.
  const ControlMesh ico = make_icosphere(2);
  const Eigen::Matrix3Xd X = activesurf::testing::perturbed_sphere(ico, 0.05);
  const Eigen::Matrix3Xd L = limit_positions(ico.mesh, X);
  for (int t : {0, 7, 100}) {
    const LoopPatch patch(ico.mesh, t);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d c = activesurf::testing::corner_coordinates(k);
      const Eigen::Vector2d s = c + 1e-7 * (Eigen::Vector2d(1.0 / 3, 1.0 / 3) - c);
      const PatchShape B = patch.evaluate(s);
      Eigen::Vector3d x = Eigen::Vector3d::Zero();
      for (std::size_t a = 0; a < patch.controls().size(); ++a) x += B(0, a) * X.col(patch.controls()[a]);
      EXPECT_LT((x - L.col(ico.mesh.triangle(t)[k])).norm(), 1e-6);
    }
  }
}
