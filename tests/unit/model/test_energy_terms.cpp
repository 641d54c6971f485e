// Energy terms: residual = gradient of the element energy, Jacobian = derivative of the
// residual (both against central finite differences), invariances, and analytic values.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>

#include "geometry/sphere_fit.hpp"
#include "mesh/icosphere.hpp"
#include "model/bending_term.hpp"
#include "model/tension_term.hpp"
#include "support/test_meshes.hpp"

using namespace activesurf;
using activesurf::testing::first_element;

namespace {

// Moves element dof i (control a = i / 3 in table order, component i % 3) by h.
Eigen::Matrix3Xd moved(const Eigen::Matrix3Xd& X, const BasisTable& table, int e, int i, double h) {
  Eigen::Matrix3Xd Y = X;
  Y(i % 3, table.controls(e)[i / 3]) += h;
  return Y;
}

template <typename Term, typename Energy>
void check_derivatives(const Term& term, Energy energy, const char* name) {
  const ControlMesh ico = make_icosphere(2);
  const Eigen::Matrix3Xd X = activesurf::testing::perturbed_sphere(ico, 0.08, 21);
  const BasisTable table(ico.mesh, triangle_rule(6));
  for (bool regular : {true, false}) {
    const int e = first_element(ico.mesh, regular);
    const ElementDerivatives d = element_derivatives<true>(term, table, e, X);
    EXPECT_NEAR(d.value, energy(table, e, X), 1e-14 * std::abs(d.value)) << name;
    const int n = static_cast<int>(d.gradient.size());
    const double h = 1e-6;
    Eigen::VectorXd fd_grad(n);
    Eigen::MatrixXd fd_hess(n, n);
    for (int i = 0; i < n; ++i) {
      const auto Xp = moved(X, table, e, i, h), Xm = moved(X, table, e, i, -h);
      fd_grad[i] = (energy(table, e, Xp) - energy(table, e, Xm)) / (2 * h);
      fd_hess.col(i) = (element_derivatives<true>(term, table, e, Xp).gradient -
                        element_derivatives<true>(term, table, e, Xm).gradient) / (2 * h);
    }
    EXPECT_LT((fd_grad - d.gradient).norm(), 1e-6 * d.gradient.norm()) << name << (regular ? " regular" : " irregular");
    EXPECT_LT((fd_hess - d.hessian).norm(), 1e-6 * d.hessian.norm()) << name << (regular ? " regular" : " irregular");
    EXPECT_LT((d.hessian - d.hessian.transpose()).norm(), 1e-12 * d.hessian.norm()) << name;
    // The first-order (residual-only) path gives the same value and gradient.
    const ElementDerivatives first = element_derivatives<false>(term, table, e, X);
    EXPECT_LT((first.gradient - d.gradient).norm(), 1e-14 * d.gradient.norm()) << name;
  }
}

// Sum of a term's energy and dof gradient over the whole mesh.
template <typename Term>
std::pair<double, Eigen::Matrix3Xd> total(const Term& term, const BasisTable& table, const Eigen::Matrix3Xd& X) {
  double value = 0;
  Eigen::Matrix3Xd force = Eigen::Matrix3Xd::Zero(3, X.cols());
  for (int e = 0; e < table.num_elements(); ++e) {
    const auto d = element_derivatives<true>(term, table, e, X);
    value += d.value;
    for (std::size_t a = 0; a < table.controls(e).size(); ++a)
      force.col(table.controls(e)[a]) += d.gradient.template segment<3>(3 * a);
  }
  return {value, force};
}

}  // namespace

TEST(TensionTerm, ResidualAndJacobianAreExactDerivativesOfTheEnergy) {
  const ControlMesh ico = make_icosphere(2);
  const BasisTable table(ico.mesh, triangle_rule(6));
  // A non-uniform material tension field.
  std::vector<double> gamma(table.num_elements() * table.num_points());
  for (std::size_t i = 0; i < gamma.size(); ++i) gamma[i] = 1.0 + 0.3 * std::sin(0.1 * i);
  const TensionTerm term(table, gamma);
  check_derivatives(term, [&](const BasisTable& t, int e, const Eigen::Matrix3Xd& X) { return element_value(term, t, e, X); }, "tension");
}

TEST(BendingTerm, ResidualAndJacobianAreExactDerivativesOfTheEnergy) {
  const BendingTerm term(0.7, 1.3);
  check_derivatives(term, [&](const BasisTable& t, int e, const Eigen::Matrix3Xd& X) { return element_value(term, t, e, X); }, "bending");
}

TEST(EnergyTerms, RigidMotionsLeaveEnergiesUnchangedAndForcesBalanced) {
  const ControlMesh ico = make_icosphere(2);
  const Eigen::Matrix3Xd X = activesurf::testing::perturbed_sphere(ico, 0.08, 5);
  const BasisTable table(ico.mesh, triangle_rule(6));
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -1).normalized()).toRotationMatrix();
  const Eigen::Matrix3Xd Y = (R * X).colwise() + Eigen::Vector3d(0.4, -1.0, 2.0);
  const TensionTerm tension(table, 1.0);
  const BendingTerm bending(0.5, 0.8);
  auto check = [&](const auto& term, const char* name) {
    const auto [E, F] = total(term, table, X);
    EXPECT_NEAR(total(term, table, Y).first, E, 1e-12 * std::abs(E)) << name;
    // The conservative residual is orthogonal to rigid translations and rotations.
    EXPECT_LT(F.rowwise().sum().norm(), 1e-12 * F.norm()) << name;
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
    for (Eigen::Index a = 0; a < X.cols(); ++a) torque += Eigen::Vector3d(X.col(a)).cross(Eigen::Vector3d(F.col(a)));
    EXPECT_LT(torque.norm(), 1e-12 * F.norm()) << name;
  };
  check(tension, "tension");
  check(bending, "bending");
}

TEST(BendingTerm, SphereBendingEnergyConvergesToEightPiKappa) {
  // Helfrich energy of a sphere with C0 = 0 is 8 pi kappa whatever the radius.
  const double kappa = 0.3;
  const BendingTerm bending(kappa, 0.0);
  std::vector<double> err;
  for (int level = 2; level <= 4; ++level) {
    const ControlMesh ico = make_icosphere(level);
    const Eigen::Matrix3Xd X = fit_sphere(ico.mesh, ico.positions, 1.7);
    const BasisTable table(ico.mesh, triangle_rule(6));
    double E = 0;
    for (int e = 0; e < table.num_elements(); ++e) E += element_value(bending, table, e, X);
    err.push_back(std::abs(E / (8 * std::numbers::pi * kappa) - 1));
    std::printf("level %d  E/(8 pi kappa) - 1 = %.3e\n", level, err.back());
  }
  EXPECT_LT(err.back(), 1e-3);
  EXPECT_LT(err[2], err[1]);
}
