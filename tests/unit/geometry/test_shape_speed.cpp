#include <gtest/gtest.h>

#include "geometry/limit_positions.hpp"
#include "geometry/shape_speed.hpp"
#include "mesh/icosphere.hpp"

using namespace activesurf;

namespace {
struct Sphere {
  ControlMesh c;
  Eigen::SparseMatrix<double> limit;
  explicit Sphere(int level) : c(make_icosphere(level)), limit(limit_position_matrix(c.mesh)) {}
  double speed(const Eigen::Matrix3Xd& V) const { return shape_speed(c.mesh, limit, c.positions, V); }
  Eigen::Matrix3Xd rigid() const {
    const Eigen::Vector3d U(0.3, -0.2, 0.5), omega(0.7, 0.1, -0.4);
    Eigen::Matrix3Xd V(3, c.positions.cols());
    for (Eigen::Index i = 0; i < V.cols(); ++i) V.col(i) = U + omega.cross(c.positions.col(i));
    return V;
  }
};
}  // namespace

TEST(ShapeSpeed, RigidMotionsDoNotCount) {
  const Sphere s(2);
  EXPECT_LT(s.speed(s.rigid()), 1e-13);
}

TEST(ShapeSpeed, UniformExpansionMovesTheSurfaceAtItsRate) {
  // v = eps x: every limit point moves outwards at eps |x| (the limit surface of the unit
  // icosphere's control points lies just inside the unit sphere); adding a rigid motion
  // changes nothing.
  const Sphere s(3);
  const double eps = 0.01;
  const Eigen::Matrix3Xd V = eps * s.c.positions;
  const Eigen::Matrix3Xd x = limit_positions(s.c.mesh, s.c.positions);
  const double r_max = x.colwise().norm().maxCoeff(), r_min = x.colwise().norm().minCoeff();
  EXPECT_LE(s.speed(V), eps * r_max * (1 + 1e-3));
  EXPECT_GE(s.speed(V), eps * r_min * (1 - 1e-2));
  EXPECT_NEAR(s.speed(V + s.rigid()), s.speed(V), 1e-14);
}

TEST(ShapeSpeed, TangentialFlowCountsOnlyThroughTheDiscretisationErrorWhichVanishesUnderRefinement) {
  // Differential rotation about z (angular velocity growing with height): tangential to the
  // sphere, not rigid. Its normal part on the limit surface is a discretisation error, O(h).
  auto twist_speed = [](int level) {
    const Sphere s(level);
    Eigen::Matrix3Xd V(3, s.c.positions.cols());
    for (Eigen::Index i = 0; i < V.cols(); ++i)
      V.col(i) = s.c.positions(2, i) * Eigen::Vector3d::UnitZ().cross(s.c.positions.col(i));
    return s.speed(V) / V.colwise().norm().maxCoeff();
  };
  const double coarse = twist_speed(3), fine = twist_speed(4);
  EXPECT_LT(coarse, 0.02);
  EXPECT_GT(coarse / fine, 1.8);  // h halves: measured 2.1-2.2, first order
}
