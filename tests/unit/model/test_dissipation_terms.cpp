// Dissipation potential: derivatives against finite differences, quadratic structure,
// and zero dissipation for rigid motions.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "mesh/icosphere.hpp"
#include "model/dissipation_terms.hpp"
#include "support/test_meshes.hpp"

using namespace activesurf;
using activesurf::testing::first_element;

namespace {

struct Fixture {
  ControlMesh ico = make_icosphere(2);
  Eigen::Matrix3Xd X = activesurf::testing::perturbed_sphere(ico, 0.08, 9);
  Eigen::Matrix3Xd V = activesurf::testing::seeded_random(ico.mesh.num_vertices(), 104);
  BasisTable table{ico.mesh, triangle_rule(6)};
};

}  // namespace

TEST(DissipationTerm, GradientAndAllHessianBlocksMatchFiniteDifferences) {
  Fixture s;
  const DissipationTerm term(1.3, 0.7);
  for (bool regular : {true, false}) {
    const int e = first_element(s.ico.mesh, regular);
    const auto controls = s.table.controls(e);
    const int K = static_cast<int>(controls.size());
    const ElementDerivatives d = element_derivatives<true>(term, s.table, e, s.X, s.V);
    EXPECT_NEAR(d.value, element_value(term, s.table, e, s.X, s.V), 1e-13 * d.value);
    const double h = 1e-6;
    Eigen::VectorXd fd_grad(6 * K);
    Eigen::MatrixXd fd_hess(6 * K, 6 * K);
    for (int i = 0; i < 6 * K; ++i) {
      Eigen::Matrix3Xd Xp = s.X, Xm = s.X, Vp = s.V, Vm = s.V;
      const int a = (i % (3 * K)) / 3, k = i % 3;
      auto& plus = i < 3 * K ? Xp : Vp;
      auto& minus = i < 3 * K ? Xm : Vm;
      plus(k, controls[a]) += h;
      minus(k, controls[a]) -= h;
      fd_grad[i] = (element_value(term, s.table, e, Xp, Vp) - element_value(term, s.table, e, Xm, Vm)) / (2 * h);
      fd_hess.col(i) = (element_derivatives<true>(term, s.table, e, Xp, Vp).gradient -
                        element_derivatives<true>(term, s.table, e, Xm, Vm).gradient) / (2 * h);
    }
    EXPECT_LT((fd_grad - d.gradient).norm(), 1e-6 * d.gradient.norm());
    // M = d2R/dV2 and d(M V)/dX, the two blocks the Jacobian uses.
    const auto M = d.hessian.bottomRightCorner(3 * K, 3 * K);
    const auto dMV_dX = d.hessian.bottomLeftCorner(3 * K, 3 * K);
    EXPECT_LT((fd_hess.bottomRightCorner(3 * K, 3 * K) - M).norm(), 1e-6 * M.norm());
    EXPECT_LT((fd_hess.bottomLeftCorner(3 * K, 3 * K) - dMV_dX).norm(), 1e-6 * dMV_dX.norm());
    // R is quadratic in V: R = V.M.V / 2 and dR/dV = M V.
    Eigen::VectorXd v(3 * K);
    for (int a = 0; a < K; ++a) v.segment<3>(3 * a) = s.V.col(controls[a]);
    EXPECT_NEAR(0.5 * v.dot(M * v), d.value, 1e-12 * d.value);
    EXPECT_LT((M * v - d.gradient.tail(3 * K)).norm(), 1e-12 * d.gradient.norm());
  }
}

TEST(DissipationTerm, RigidVelocitiesDissipateOnlyThroughFrictionAndMIsPositiveDefinite) {
  Fixture s;
  const DissipationTerm viscous(1.0, 0.0), friction(0.0, 2.0), both(1.0, 0.5);
  const Eigen::Vector3d u(0.3, -0.2, 0.5), omega(0.4, 0.1, -0.7);
  Eigen::Matrix3Xd rigid(3, s.X.cols());
  for (Eigen::Index a = 0; a < s.X.cols(); ++a) rigid.col(a) = u + omega.cross(Eigen::Vector3d(s.X.col(a)));
  double r_visc = 0, r_fric = 0, r_ref = 0;
  for (int e = 0; e < s.table.num_elements(); ++e) {
    r_visc += element_value(viscous, s.table, e, s.X, rigid);
    r_fric += element_value(friction, s.table, e, s.X, rigid);
    r_ref += element_value(viscous, s.table, e, s.X, s.V);
  }
  EXPECT_LT(std::abs(r_visc), 1e-13 * r_ref);
  EXPECT_GT(r_fric, 0);
  const auto d = element_derivatives<true>(both, s.table, first_element(s.ico.mesh, false), s.X, s.V);
  const int n = static_cast<int>(d.gradient.size()) / 2;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(d.hessian.bottomRightCorner(n, n));
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
}
