#include <gtest/gtest.h>

#include <cmath>
#include <random>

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
  // Face (1, 2, 3) stays equilateral with side 2*sqrt(2); moving vertex 0 to (3, 3, 3) makes
  // face (0, 1, 3) the triangle with squared edges 36, 8, 36 (sum 80) and area 2 sqrt(17)
  // (cross product (-8, 12, -8)), so I_e = (sqrt(3) / 2) 80 / (2 sqrt(17)) = 20 sqrt(51) / 17.
  Eigen::Matrix3Xd X = regular_tetrahedron();
  X.col(0) = Eigen::Vector3d(3, 3, 3);
  const auto q = mesh_quality(tetrahedron(), X);
  EXPECT_NEAR(q.I[1], 20 * std::sqrt(51.0) / 17, 1e-12);
  EXPECT_NEAR(q.I[3], 6.0, 1e-12);
  double mean = 0;
  for (int t = 0; t < 4; ++t) mean += q.J[t] * q.J[t];  // J^2 = A / <A> averages to 1
  EXPECT_NEAR(mean / 4, 1.0, 1e-12);
  EXPECT_LT(q.J[3], 1.0);
}

// I_e measures shape only: unchanged by scaling, rotating and translating the mesh; and the
// equilateral triangle is its minimum, so any small distortion raises it above 6.
TEST(MeshQuality, ShapeOnlyAndMinimalForEquilateralTriangles) {
  Eigen::Matrix3Xd X = regular_tetrahedron();
  X.col(0) = Eigen::Vector3d(2, 1.5, 0.5);
  const auto q = mesh_quality(tetrahedron(), X);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3Xd moved = ((3.7 * R * X).colwise() + Eigen::Vector3d(5, -2, 1)).eval();
  const auto p = mesh_quality(tetrahedron(), moved);
  for (int t = 0; t < 4; ++t) {
    EXPECT_NEAR(p.I[t], q.I[t], 1e-12 * q.I[t]);
    EXPECT_NEAR(p.J[t], q.J[t], 1e-12);
  }
  std::mt19937 gen(11);
  std::normal_distribution<double> noise(0.0, 1e-3);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix3Xd Y = regular_tetrahedron();
    for (int k = 0; k < 3; ++k) Y(k, 0) += noise(gen);
    const auto d = mesh_quality(tetrahedron(), Y);
    for (int t : {0, 1, 2}) EXPECT_GT(d.I[t], 6.0) << "trial " << trial << " face " << t;  // the faces at vertex 0
    EXPECT_NEAR(d.I[3], 6.0, 1e-12);
  }
}
