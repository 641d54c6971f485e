// The semi-implicit Euler reference scheme: exact step Jacobian, first-order convergence to
// a tight-tolerance IDA solution, and IDA's own error decreasing with its tolerance.
#include <gtest/gtest.h>

#include "assembly/cell_factory.hpp"
#include "integrators/ida_integrator.hpp"
#include "integrators/semi_implicit_euler.hpp"

using namespace activesurf;

namespace {

struct Problem {
  std::unique_ptr<MechanicsSystem> system;
  std::vector<double> y0;
};

// A prolate spheroid (aspect 1.4) relaxing under tension and bending, volume constrained.
Problem spheroid(int level) {
  CellParameters p;
  p.tension = 1.0;
  p.kappa = 0.05;
  p.viscosity = 1.0;
  p.friction = 0.5;
  p.pressure.tau_volume = 0.05;
  SphereCell cell = make_sphere_cell(level, 1.0, Eigen::Vector3d::Zero(), p);
  cell.positions = Eigen::Vector3d(1.4, 1 / std::sqrt(1.4), 1 / std::sqrt(1.4)).asDiagonal() * cell.positions;
  Problem pr;
  pr.y0.assign(cell.positions.data(), cell.positions.data() + cell.positions.size());
  pr.y0.push_back(0.0);
  cell.model.pressure.target_volume = MechanicsSystem({cell.model}).volume(0, pr.y0.data());
  pr.system = std::make_unique<MechanicsSystem>(std::vector<CellModel>{cell.model});
  return pr;
}

double max_position_difference(const std::vector<double>& a, const std::vector<double>& b, int n_positions) {
  double d = 0;
  for (int i = 0; i < n_positions; ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

std::vector<double> ida_solution(const Problem& pr, double T, double rtol) {
  IdaIntegrator ida(*pr.system, IdaOptions{.relative_tolerance = rtol, .absolute_tolerance = rtol * 1e-2});
  ida.initialize(0.0, pr.y0);
  ida.advance_to(T);
  return ida.state();
}

}  // namespace

TEST(SemiImplicitEuler, StepJacobianEqualsFiniteDifferencesOfTheStepResidual) {
  const Problem pr = spheroid(1);
  SemiImplicitEuler euler(*pr.system, EulerOptions{.dt = 0.05});
  euler.initialize(0.0, pr.y0);
  euler.advance_to(0.05);  // sets the step-n data of the next step
  const int n = pr.system->size();
  std::vector<double> u = euler.state();
  for (int i = 0; i < n; ++i) u[i] += 1e-3 * std::sin(3.0 * i);
  std::vector<double> values(pr.system->pattern().nnz());
  euler.step_jacobian(u.data(), values.data());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n), fd(n, n);
  const auto& p = pr.system->pattern();
  for (int r = 0; r < n; ++r)
    for (auto k = p.row_ptr[r]; k < p.row_ptr[r + 1]; ++k) J(r, p.cols[k]) = values[k];
  std::vector<double> Gp(n), Gm(n);
  const double h = 1e-6;
  for (int j = 0; j < n; ++j) {
    auto up = u, um = u;
    up[j] += h;
    um[j] -= h;
    euler.step_residual(up.data(), Gp.data());
    euler.step_residual(um.data(), Gm.data());
    for (int i = 0; i < n; ++i) fd(i, j) = (Gp[i] - Gm[i]) / (2 * h);
  }
  EXPECT_LT((J - fd).norm(), 1e-6 * J.norm());
}

TEST(SemiImplicitEuler, ConvergesAtFirstOrderToTheIdaSolutionAndIdaConvergesWithItsTolerance) {
  const Problem pr = spheroid(1);
  const double T = 1.0;
  const int np = 3 * pr.system->cell(0).num_vertices();
  const std::vector<double> reference = ida_solution(pr, T, 1e-10);

  std::vector<double> dts = {0.1, 0.05, 0.025, 0.0125}, errors;
  double previous_energy = 1e300;
  for (double dt : dts) {
    SemiImplicitEuler euler(*pr.system, EulerOptions{.dt = dt});
    euler.initialize(0.0, pr.y0);
    for (double t = dt; t <= T + 1e-12; t += dt) {
      euler.advance_to(t);
      if (dt == dts.back()) {  // variational scheme: the energy never increases
        const double E = pr.system->energy(0, euler.state().data());
        EXPECT_LT(E, previous_energy + 1e-12);
        previous_energy = E;
      }
    }
    errors.push_back(max_position_difference(euler.state(), reference, np));
    std::printf("Euler dt %.4f  max |X - X_ref| %.3e  (%s)\n", dt, errors.back(), euler.statistics().summary().c_str());
  }
  for (std::size_t k = 0; k + 1 < errors.size(); ++k) {
    const double order = std::log(errors[k] / errors[k + 1]) / std::log(2.0);
    std::printf("  order %.2f\n", order);
    EXPECT_GT(order, 0.85);
    EXPECT_LT(order, 1.3);
  }

  std::vector<double> ida_errors;
  for (double rtol : {1e-4, 1e-6, 1e-8}) {
    ida_errors.push_back(max_position_difference(ida_solution(pr, T, rtol), reference, np));
    std::printf("IDA rtol %.0e  max |X - X_ref| %.3e\n", rtol, ida_errors.back());
  }
  EXPECT_LT(ida_errors[1], ida_errors[0]);
  EXPECT_LT(ida_errors[2], ida_errors[1]);
  EXPECT_LT(ida_errors[2], 1e-6);
}
