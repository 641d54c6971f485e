// Global residual and Jacobian of the mechanics DAE: the assembled sparse Jacobian against
// finite differences of the assembled residual, and the Laplace law.
#include <gtest/gtest.h>

#include <numbers>

#include "assembly/cell_factory.hpp"
#include "assembly/flow_solve.hpp"
#include "assembly/mechanics_system.hpp"
#include "geometry/surface_integrals.hpp"
#include "support/test_meshes.hpp"

using namespace activesurf;

namespace {

std::vector<double> state_of(const SphereCell& cell, double pressure) {
  std::vector<double> y(cell.positions.data(), cell.positions.data() + cell.positions.size());
  if (cell.model.has_pressure_dof()) y.push_back(pressure);
  return y;
}

// Dense copy of a CSR matrix.
Eigen::MatrixXd dense(const SparsePattern& p, const std::vector<double>& values) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(p.size, p.size);
  for (int r = 0; r < p.size; ++r)
    for (auto k = p.row_ptr[r]; k < p.row_ptr[r + 1]; ++k) A(r, p.cols[k]) = values[k];
  return A;
}

}  // namespace

TEST(MechanicsSystem, SparseJacobianEqualsFiniteDifferencesOfTheResidual) {
  CellParameters params;
  params.tension_pattern = {{0, 0, 2 * std::sqrt(std::numbers::pi)}, {2, 1, 0.4}, {3, -2, 0.3}};
  params.kappa = 0.2;
  params.spontaneous_curvature = 0.7;
  params.viscosity = 1.3;
  params.friction = 0.6;
  params.pressure.tau_volume = 0.8;
  SphereCell cell = make_sphere_cell(1, 1.0, Eigen::Vector3d(0.1, 0.2, -0.3), params);
  cell.positions += 0.05 * activesurf::testing::seeded_random(cell.positions.cols(), 105);
  const MechanicsSystem sys({cell.model});
  const int n = sys.size();
  std::vector<double> y = state_of(cell, 1.7), yp(n);
  for (int i = 0; i < n; ++i) yp[i] = 0.3 * std::sin(1.0 + i);
  const double t = 0.2, cj = 3.5;

  std::vector<double> values(sys.pattern().nnz());
  sys.matrix(t, y.data(), yp.data(), 1.0, cj, values.data());
  const Eigen::MatrixXd J = dense(sys.pattern(), values);

  Eigen::MatrixXd fd(n, n);
  const double h = 1e-6;
  std::vector<double> Fp(n), Fm(n), Gp(n), Gm(n);
  for (int j = 0; j < n; ++j) {
    auto yj = y, ypj = yp;
    yj[j] += h;
    sys.residual(t, yj.data(), yp.data(), Fp.data());
    yj[j] -= 2 * h;
    sys.residual(t, yj.data(), yp.data(), Fm.data());
    ypj[j] += h;
    sys.residual(t, y.data(), ypj.data(), Gp.data());
    ypj[j] -= 2 * h;
    sys.residual(t, y.data(), ypj.data(), Gm.data());
    for (int i = 0; i < n; ++i) fd(i, j) = (Fp[i] - Fm[i]) / (2 * h) + cj * (Gp[i] - Gm[i]) / (2 * h);
  }
  EXPECT_LT((J - fd).norm(), 1e-6 * J.norm());
  // Every nonzero of the true Jacobian lies in the pattern (no dropped entry).
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (std::abs(fd(i, j)) > 1e-8 * J.norm()) {
        EXPECT_GE(sys.pattern().find(i, j), 0) << i << ", " << j;
      }
}

// The volume the constraint row holds and the pressure force are the production path's own
// (CellOperator), not a model term's: checked against the geometry layer's volume of the
// limit surface. With Xdot = 0 the row is (V - V0) / tau_V; its change for a unit velocity
// of dof j is dV/dX_j; and the pressure enters the position rows as -P dV/dX.
TEST(MechanicsSystem, VolumeRowAndPressureForceAreTheEnclosedVolumeAndItsGradient) {
  CellParameters params;
  params.friction = 0.4;
  params.pressure.tau_volume = 0.3;
  SphereCell cell = make_sphere_cell(2, 1.0, Eigen::Vector3d(0.2, -0.1, 0.3), params);
  cell.positions += 0.05 * activesurf::testing::seeded_random(cell.positions.cols(), 21);
  const MechanicsSystem sys({cell.model});
  const int n = sys.size(), p = sys.pressure_dof(0);
  const double V0 = cell.model.pressure.target_volume, tau = params.pressure.tau_volume;
  std::vector<double> y = state_of(cell, 0.7), zero(n, 0.0), F(n), G(n);
  sys.residual(0.0, y.data(), zero.data(), F.data());
  const double V = measure_surface(*cell.model.table, cell.positions).volume;
  EXPECT_NEAR(V0 + tau * F[p], V, 1e-12 * V);
  EXPECT_GT(std::abs(V - V0), 1e-4);  // the perturbation changed the volume: the row is not trivially 0

  // dV/dX by central differences of the geometry layer's volume.
  Eigen::VectorXd grad(n - 1);
  const double h = 1e-6;
  for (int j = 0; j < n - 1; ++j) {
    Eigen::Matrix3Xd Xp = cell.positions, Xm = cell.positions;
    Xp.data()[j] += h;
    Xm.data()[j] -= h;
    grad[j] = (measure_surface(*cell.model.table, Xp).volume - measure_surface(*cell.model.table, Xm).volume) / (2 * h);
  }
  Eigen::VectorXd row(n - 1), force(n - 1);
  std::vector<double> yp(n, 0.0), y2 = y;
  y2[p] += 1.0;
  sys.residual(0.0, y2.data(), zero.data(), G.data());
  for (int j = 0; j < n - 1; ++j) {
    yp.assign(n, 0.0);
    yp[j] = 1.0;
    std::vector<double> H(n);
    sys.residual(0.0, y.data(), yp.data(), H.data());
    row[j] = H[p] - F[p];
    force[j] = G[j] - F[j];
  }
  EXPECT_LT((row - grad).norm(), 1e-7 * grad.norm());
  EXPECT_LT((force + grad).norm(), 1e-7 * grad.norm());
}

// Uniform tension, volume constrained: P = 2 gamma / R - kappa C0 (2/R - C0) / R
// (dE/dR = P dV/dR with E = 4 pi R^2 gamma + 2 pi kappa (2 - C0 R)^2; the uniform balance
// of paper Eq. 35), and no flow but the small spurious flow the discrete sphere's geometric
// error drives (largest next to the valence-5 vertices, docs/sphere-flow.md).
std::vector<double> laplace_pressure_errors(double kappa, double c0, int max_level, double* max_speed) {
  const double gamma = 1.5, R = 1.2;
  const double exact = 2 * gamma / R - kappa * c0 * (2 / R - c0) / R;
  SundialsContext ctx;
  std::vector<double> err;
  *max_speed = 0;
  for (int level = 1; level <= max_level; ++level) {
    CellParameters p;
    p.tension = gamma;
    p.kappa = kappa;
    p.spontaneous_curvature = c0;
    p.friction = 1.0;
    const SphereCell cell = make_sphere_cell(level, R, Eigen::Vector3d::Zero(), p);
    const MechanicsSystem sys({cell.model});
    const auto flow = solve_instantaneous_flow(sys, 0.0, state_of(cell, 0.0), ctx);
    const double P = flow.y[sys.pressure_dof(0)];
    err.push_back(std::abs(P - exact) / exact);
    for (int i = 0; i < 3 * cell.model.num_vertices(); ++i) *max_speed = std::max(*max_speed, std::abs(flow.ydot[i]));
    std::printf("kappa %.1f level %d  P = %.8f (exact %.8f, rel err %.2e)\n", kappa, level, P, exact, err.back());
  }
  return err;
}

TEST(MechanicsSystem, LaplaceLawWithoutBendingConvergesFast) {
  double speed = 0;
  const auto err = laplace_pressure_errors(0.0, 0.0, 3, &speed);
  EXPECT_LT(err[2], 1e-5);
  EXPECT_GE(std::log(err[1] / err[2]) / std::log(2.0), 3.0);  // h halves per level
  EXPECT_LT(speed, 5e-3);  // gamma / eta ~ 1.5: the spurious flow is three orders smaller
}

TEST(MechanicsSystem, LaplaceLawWithBendingIncludesTheBendingPressure) {
  double speed = 0;
  const auto err = laplace_pressure_errors(0.3, 0.8, 3, &speed);
  EXPECT_LT(err[1], 1e-4);
  EXPECT_LT(err[2], 1e-4);  // 7 % away if the bending pressure had the wrong sign
}

TEST(SphereCells, OfOneLevelAndRuleShareOneMeshAndBasisTable) {
  // A sheet's cells are built at one level: their (immutable) mesh and basis table are one
  // object, so that per-mesh caches (the adhesion's interaction table) hold one copy, not one
  // per cell. The state that is the cell's own (positions, tension samples) stays hers.
  CellParameters p;
  SphereCell a = make_sphere_cell(2, 1.0, Eigen::Vector3d::Zero(), p);
  const SphereCell b = make_sphere_cell(2, 2.0, Eigen::Vector3d(3, 0, 0), p);
  EXPECT_EQ(a.model.mesh.get(), b.model.mesh.get());
  EXPECT_EQ(a.model.table.get(), b.model.table.get());
  EXPECT_NEAR((b.positions.colwise() - Eigen::Vector3d(3, 0, 0)).norm(), 2 * a.positions.norm(), 1e-12);
  p.quadrature_points = 3;
  const SphereCell c = make_sphere_cell(2, 1.0, Eigen::Vector3d::Zero(), p);
  EXPECT_NE(c.model.table.get(), a.model.table.get());
  EXPECT_EQ(c.model.table->num_points(), 3);
  EXPECT_NE(make_sphere_cell(1, 1.0, Eigen::Vector3d::Zero(), p).model.mesh.get(), a.model.mesh.get());
}
