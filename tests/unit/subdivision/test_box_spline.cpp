#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "subdivision/box_spline.hpp"
#include "support/test_meshes.hpp"

using namespace activesurf;
using activesurf::testing::random_points;

namespace {
// Planar lattice coordinates (in the lattice basis a1, a2) of the 12 regular-patch
// vertices, from the adjacency stated in box_spline.hpp: element (3, 6, 7) = (0, a1, a2).
const int kLattice[12][2] = {{0, -1}, {-1, 0}, {1, -1}, {0, 0}, {-1, 1}, {2, -1},
                             {1, 0},  {0, 1},  {-1, 2}, {2, 0}, {1, 1},  {0, 2}};
}  // namespace

TEST(BoxSpline, PartitionOfUnityWithVanishingDerivativeSums) {
  for (const auto& s : random_points(50)) {
    const RegularShape B = box_spline_shape(s);
    EXPECT_NEAR(B.row(kValue).sum(), 1.0, 1e-14);
    for (int r = kD1; r <= kD22; ++r) EXPECT_NEAR(B.row(r).sum(), 0.0, 1e-13);
    EXPECT_GE(B.row(kValue).minCoeff(), -1e-15);
  }
}

TEST(BoxSpline, CornerValuesAreLoopsRegularLimitMask) {
  // At a valence-6 vertex the limit point is X_v / 2 + (sum of the ring) / 12.
  const RegularShape B = box_spline_shape(Eigen::Vector2d(0, 0));  // corner 3
  for (int a = 0; a < 12; ++a) {
    const bool ring = (a == 0 || a == 1 || a == 2 || a == 4 || a == 6 || a == 7);
    EXPECT_NEAR(B(kValue, a), a == 3 ? 0.5 : ring ? 1.0 / 12 : 0.0, 1e-15) << a;
  }
  const RegularShape B6 = box_spline_shape(Eigen::Vector2d(1, 0));  // corner 6
  EXPECT_NEAR(B6(kValue, 6), 0.5, 1e-15);
  for (int a : {2, 3, 5, 7, 9, 10}) EXPECT_NEAR(B6(kValue, a), 1.0 / 12, 1e-15) << a;
}

TEST(BoxSpline, PlanarLatticeReproducesTheAffinePlaneWithZeroCurvature) {
  // Any affine image of the regular lattice: the limit surface is the same affine image of
  // the parameter plane, x(s) = x0 + s1 a1 + s2 a2, with vanishing second derivatives.
  const Eigen::Vector3d x0(0.3, -1.2, 2.0), a1(1.1, 0.2, -0.4), a2(0.3, 0.9, 0.5);
  Eigen::Matrix<double, 3, 12> X;
  for (int a = 0; a < 12; ++a) X.col(a) = x0 + kLattice[a][0] * a1 + kLattice[a][1] * a2;
  for (const auto& s : random_points(30)) {
    const RegularShape B = box_spline_shape(s);
    const Eigen::Vector3d x = X * B.row(kValue).transpose();
    EXPECT_LT((x - (x0 + s[0] * a1 + s[1] * a2)).norm(), 1e-13);
    EXPECT_LT((X * B.row(kD1).transpose() - a1).norm(), 1e-13);
    EXPECT_LT((X * B.row(kD2).transpose() - a2).norm(), 1e-13);
    for (int r = kD11; r <= kD22; ++r) EXPECT_LT((X * B.row(r).transpose()).norm(), 1e-12);
  }
}

TEST(BoxSpline, DerivativesMatchFiniteDifferences) {
  const double h = 1e-6;
  for (const auto& s : random_points(10)) {
    const RegularShape B = box_spline_shape(s);
    for (int i = 0; i < 2; ++i) {
      Eigen::Vector2d d = Eigen::Vector2d::Zero();
      d[i] = h;
      const RegularShape Bp = box_spline_shape(s + d), Bm = box_spline_shape(s - d);
      const Eigen::Matrix<double, 1, 12> fd = (Bp.row(kValue) - Bm.row(kValue)) / (2 * h);
      EXPECT_LT((fd - B.row(kD1 + i)).norm(), 1e-8);
      const Eigen::Matrix<double, 1, 12> fd2 = (Bp.row(kD1) - Bm.row(kD1)) / (2 * h);
      EXPECT_LT((fd2 - B.row(i == 0 ? kD11 : kD12)).norm(), 1e-7);
      const Eigen::Matrix<double, 1, 12> fd3 = (Bp.row(kD2) - Bm.row(kD2)) / (2 * h);
      EXPECT_LT((fd3 - B.row(i == 0 ? kD12 : kD22)).norm(), 1e-7);
    }
  }
}
