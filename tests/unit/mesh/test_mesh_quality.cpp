#include <gtest/gtest.h>

#include <cmath>

#include "mesh/mesh_quality.hpp"

using namespace activesurf;

namespace {
// A tetrahedron whose first vertex can be moved to distort three of its faces.
TriangleMesh tetrahedron() { return TriangleMesh(4, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}); }
Eigen::Matrix3Xd regular_tetrahedron() {
  Eigen::Matrix3Xd X(3, 4);
  X << 1, 1, -1, -1,  //
      1, -1, 1, -1,   //
      1, -1, -1, 1;
  return X;
}
}  // namespace

TEST(MeshQuality, EquilateralTrianglesOfEqualAreaGiveSixAndOne) {
  const auto q = mesh_quality(tetrahedron(), 2.5 * regular_tetrahedron());
  for (int t = 0; t < 4; ++t) {
    EXPECT_NEAR(q.I[t], 6.0, 1e-12);
    EXPECT_NEAR(q.J[t], 1.0, 1e-12);
  }
}

TEST(MeshQuality, MatchesHandComputedValuesOfADistortedTriangle) {
  // Face (1, 2, 3) stays equilateral with side 2*sqrt(2); moving vertex 0 changes the others.
  Eigen::Matrix3Xd X = regular_tetrahedron();
  X.col(0) = Eigen::Vector3d(3, 3, 3);
  const auto q = mesh_quality(tetrahedron(), X);
  const Eigen::Vector3d a = X.col(0), b = X.col(1), c = X.col(3);  // face (0, 1, 3)
  const double area = 0.5 * (b - a).cross(c - a).norm();
  const double l2 = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
  EXPECT_NEAR(q.I[1], std::sqrt(3.0) / 2 * l2 / area, 1e-12);
  EXPECT_GT(q.I[1], 6.0);
  EXPECT_NEAR(q.I[3], 6.0, 1e-12);
  double mean = 0;
  for (int t = 0; t < 4; ++t) mean += q.J[t] * q.J[t];  // J^2 = A / <A> averages to 1
  EXPECT_NEAR(mean / 4, 1.0, 1e-12);
  EXPECT_LT(q.J[3], 1.0);
}
