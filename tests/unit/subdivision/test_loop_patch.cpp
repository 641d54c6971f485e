#include <gtest/gtest.h>

#include <random>

#include "mesh/icosphere.hpp"
#include "mesh/mesh_error.hpp"
#include "subdivision/basis_table.hpp"
#include "subdivision/box_spline.hpp"
#include "subdivision/loop_patch.hpp"
#include "support/test_meshes.hpp"

using namespace activesurf;
using activesurf::testing::first_element;
using activesurf::testing::random_points;
using activesurf::testing::corner_coordinates;

namespace {

// Position of the limit surface of element e at s.
Eigen::Vector3d limit_point(const LoopPatch& p, const Eigen::Matrix3Xd& X, const Eigen::Vector2d& s,
                            Eigen::Vector3d* normal = nullptr) {
  const PatchShape B = p.evaluate(s);
  Eigen::Vector3d x = Eigen::Vector3d::Zero(), e1 = x, e2 = x;
  for (std::size_t a = 0; a < p.controls().size(); ++a) {
    x += B(kValue, a) * X.col(p.controls()[a]);
    e1 += B(kD1, a) * X.col(p.controls()[a]);
    e2 += B(kD2, a) * X.col(p.controls()[a]);
  }
  if (normal) *normal = e1.cross(e2).normalized();
  return x;
}

}  // namespace

TEST(LoopPatch, ClosedFormAgreesWithExplicitLoopRefinementOnRegularPatches) {
  // Subdividing with Loop's masks and evaluating the closed form on a sub-patch must give
  // the closed form of the original patch: a wrong polynomial or ordering would not be
  // refinable with Loop's rules.
  const ControlMesh ico = make_icosphere(2);
  const LoopPatch patch(ico.mesh, first_element(ico.mesh, true));
  ASSERT_TRUE(patch.regular());
  ASSERT_EQ(patch.controls().size(), 12u);
  for (const auto& s : random_points(20)) {
    const PatchShape closed = box_spline_shape(s);
    for (int levels : {1, 2, 3})
      EXPECT_LT((patch.evaluate(s, levels) - closed).cwiseAbs().maxCoeff(), 1e-12) << levels;
  }
}

TEST(LoopPatch, IrregularPatchHasValencePlusSixControlsAndIsLevelIndependent) {
  const ControlMesh ico = make_icosphere(2);
  const LoopPatch patch(ico.mesh, first_element(ico.mesh, false));
  ASSERT_FALSE(patch.regular());
  EXPECT_EQ(patch.controls().size(), 5u + 6u);
  for (const auto& s : random_points(20)) {
    const PatchShape B = patch.evaluate(s);
    // Round-off relative to the largest entry (the second derivatives reach ~10).
    EXPECT_LT((patch.evaluate(s, 5) - B).cwiseAbs().maxCoeff(), 1e-12 * B.cwiseAbs().maxCoeff());
  }
}

TEST(LoopPatch, DerivativesOnIrregularPatchesMatchFiniteDifferences) {
  const ControlMesh ico = make_icosphere(2);
  const LoopPatch patch(ico.mesh, first_element(ico.mesh, false));
  const double h = 1e-6;
  for (const auto& s : random_points(10, 17)) {
    const PatchShape B = patch.evaluate(s);
    for (int i = 0; i < 2; ++i) {
      Eigen::Vector2d d = Eigen::Vector2d::Zero();
      d[i] = h;
      const PatchShape Bp = patch.evaluate(s + d), Bm = patch.evaluate(s - d);
      const PatchShape fd = (Bp - Bm) / (2 * h);
      EXPECT_LT((fd.row(kValue) - B.row(kD1 + i)).cwiseAbs().maxCoeff(), 1e-7);
      EXPECT_LT((fd.row(kD1) - B.row(i == 0 ? kD11 : kD12)).cwiseAbs().maxCoeff(), 1e-6);
      EXPECT_LT((fd.row(kD2) - B.row(i == 0 ? kD12 : kD22)).cwiseAbs().maxCoeff(), 1e-6);
    }
  }
}

TEST(LoopPatch, ApproachesLoopsLimitMaskAtAnExtraordinaryVertex) {
  const ControlMesh ico = make_icosphere(1);
  const auto& m = ico.mesh;
  const int e = first_element(m, false);
  const LoopPatch patch(m, e);
  int corner = 0;
  while (m.is_regular(m.triangle(e)[corner])) ++corner;
  const int v = m.triangle(e)[corner];
  const double chi = loop_limit_chi(5);
  // Approach the corner along the element's interior; the basis is continuous there.
  const Eigen::Vector2d centre(1.0 / 3, 1.0 / 3), c = corner_coordinates(corner);
  for (double eps : {1e-4, 1e-6}) {
    const PatchShape B = patch.evaluate(c + eps * (centre - c));
    for (std::size_t a = 0; a < patch.controls().size(); ++a) {
      const int w = patch.controls()[a];
      const auto ring = m.neighbours(v);
      const bool in_ring = std::find(ring.begin(), ring.end(), w) != ring.end();
      const double mask = w == v ? 1 - 5 * chi : in_ring ? chi : 0.0;
      EXPECT_NEAR(B(kValue, a), mask, 20 * eps) << "control " << w;
    }
  }
  EXPECT_THROW(patch.evaluate(c), std::domain_error);
}

TEST(LoopPatch, PlanarControlPointsGiveAPlanarSurfaceWithZeroCurvature) {
  const ControlMesh ico = make_icosphere(2);
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> d(-1, 1);
  for (bool regular : {true, false}) {
    const LoopPatch patch(ico.mesh, first_element(ico.mesh, regular));
    // Control points scattered in the plane through p0 spanned by t1, t2.
    const Eigen::Vector3d p0(0.2, 0.1, -0.3), t1(1, 0.5, 0), t2(0, 0.3, 1);
    const Eigen::Vector3d normal = t1.cross(t2).normalized();
    Eigen::Matrix3Xd X = Eigen::Matrix3Xd::Zero(3, ico.mesh.num_vertices());
    for (int c : patch.controls()) X.col(c) = p0 + d(gen) * t1 + d(gen) * t2;
    for (const auto& s : random_points(10)) {
      const PatchShape B = patch.evaluate(s);
      Eigen::Vector3d x = Eigen::Vector3d::Zero();
      Eigen::Matrix<double, 3, 5> derivs = Eigen::Matrix<double, 3, 5>::Zero();
      for (std::size_t a = 0; a < patch.controls().size(); ++a) {
        x += B(kValue, a) * X.col(patch.controls()[a]);
        for (int r = 0; r < 5; ++r) derivs.col(r) += B(kD1 + r, a) * X.col(patch.controls()[a]);
      }
      EXPECT_NEAR((x - p0).dot(normal), 0.0, 1e-13);
      for (int r = 0; r < 5; ++r) EXPECT_NEAR(derivs.col(r).dot(normal), 0.0, 1e-12);  // C_ij = 0
    }
  }
}

TEST(LoopPatch, SurfaceIsC1AcrossEveryEdgeIncludingIrregularOnes) {
  const ControlMesh ico = make_icosphere(1);  // every second edge touches a valence-5 vertex
  const auto& m = ico.mesh;
  const Eigen::Matrix3Xd X = activesurf::testing::perturbed_sphere(ico, 0.05);
  std::vector<LoopPatch> patches;
  for (int t = 0; t < m.num_triangles(); ++t) patches.emplace_back(m, t);
  auto edge_point = [&](int t, int v0, int v1, double tau) {
    const auto& tri = m.triangle(t);
    const int k0 = static_cast<int>(std::find(tri.begin(), tri.end(), v0) - tri.begin());
    const int k1 = static_cast<int>(std::find(tri.begin(), tri.end(), v1) - tri.begin());
    return Eigen::Vector2d((1 - tau) * corner_coordinates(k0) + tau * corner_coordinates(k1));
  };
  int irregular_edges = 0;
  for (const auto& e : m.edges()) {
    irregular_edges += !m.is_regular(e.v0) || !m.is_regular(e.v1);
    for (double tau : {0.01, 0.2, 0.5, 0.8, 0.99}) {
      Eigen::Vector3d n0, n1;
      const Eigen::Vector3d x0 = limit_point(patches[e.t0], X, edge_point(e.t0, e.v0, e.v1, tau), &n0);
      const Eigen::Vector3d x1 = limit_point(patches[e.t1], X, edge_point(e.t1, e.v0, e.v1, tau), &n1);
      EXPECT_LT((x0 - x1).norm(), 1e-13) << "edge " << e.v0 << "-" << e.v1 << " tau " << tau;
      EXPECT_LT((n0 - n1).norm(), 1e-11) << "edge " << e.v0 << "-" << e.v1 << " tau " << tau;
    }
  }
  EXPECT_EQ(irregular_edges, 60);
}

TEST(BasisTable, PartitionOfUnityForEveryElementAndRule) {
  const ControlMesh ico = make_icosphere(2);
  for (int points : {3, 6, 12}) {
    const BasisTable table(ico.mesh, triangle_rule(points));
    for (int e = 0; e < table.num_elements(); ++e)
      for (int q = 0; q < table.num_points(); ++q) {
        const auto B = table.shape_matrix(e, q);
        EXPECT_NEAR(B.row(kValue).sum(), 1.0, 1e-13);
        for (int r = kD1; r <= kD22; ++r) EXPECT_NEAR(B.row(r).sum(), 0.0, 1e-11);
      }
  }
}

TEST(BasisTable, RejectsMeshesWithTwoIrregularVerticesPerTriangle) {
  const ControlMesh ico = make_icosphere(0);
  EXPECT_THROW(BasisTable(ico.mesh, triangle_rule(3)), MeshError);
}
