#include "assembly/sphere_energy_fit.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "assembly/cell_model.hpp"
#include "assembly/cell_operator.hpp"
#include "assembly/cell_pattern.hpp"
#include "assembly/sparse_lu.hpp"

namespace activesurf {
namespace {

// The constrained problem as a cell: its energy terms are the functional, its volume row the
// constraint (the pressure its multiplier); the rate form at zero velocity leaves the
// dissipation out.
CellModel fit_model(std::shared_ptr<const TriangleMesh> mesh, std::shared_ptr<const BasisTable> table, double radius,
                    const SphereEnergy& e) {
  PressureControl volume;
  volume.constrained = true;
  volume.target_volume = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  TensionTerm tension(*table, e.tension);
  return CellModel{std::move(mesh), std::move(table), std::move(tension), BendingTerm(e.kappa, e.spontaneous_curvature),
                   DissipationTerm(1.0, 0.0), volume};
}

struct Newton {
  Eigen::VectorXd gradient;    // of the Lagrangian plus the tangential spring: 3n rows, then the volume row
  std::vector<double> hessian;  // in the cell pattern's order
};

// The cell's residual and Jacobian at (X, P), plus the spring mu |T_a (X_a - X0_a)|^2 / 2 on
// each control point's tangential moves (T_a = I - u_a u_a^T, u_a its direction from the centre).
Newton newton_system(const CellOperator& op, const CellPattern& pattern, const Eigen::Matrix3Xd& X, double P,
                     const Eigen::Matrix3Xd& X0, const Eigen::Matrix3Xd& u, double mu) {
  const int n = static_cast<int>(X.cols());
  std::vector<double> y(X.data(), X.data() + 3 * n), ydot(3 * n + 1, 0.0), F(3 * n + 1), block(pattern.nnz(), 0.0);
  y.push_back(P);
  const DissipationTerm none(1.0, 0.0);
  CellRequest r;
  r.y = y.data();
  r.ydot = ydot.data();
  r.dissipation = &none;
  r.F = F.data();
  r.block = block.data();
  op.evaluate(r);

  Newton out;
  out.gradient = Eigen::Map<const Eigen::VectorXd>(F.data(), 3 * n + 1);
  CsrFiller spring(pattern.pattern(), block.data());  // a vertex's own 3 x 3 block is in the pattern
  for (int a = 0; a < n; ++a) {
    const Eigen::Matrix3d T = Eigen::Matrix3d::Identity() - u.col(a) * u.col(a).transpose();
    out.gradient.segment<3>(3 * a) += mu * T * (X.col(a) - X0.col(a));
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l) spring.add(3 * a + k, 3 * a + l, mu * T(k, l));
  }
  out.hessian = std::move(block);
  return out;
}

}  // namespace

FittedSphere fit_sphere_to_energy(std::shared_ptr<const TriangleMesh> mesh, std::shared_ptr<const BasisTable> table,
                                  const Eigen::Matrix3Xd& start, double radius, const Eigen::Vector3d& centre,
                                  const SphereEnergy& energy) {
  const double stiffness = std::abs(energy.tension) + energy.kappa / (radius * radius);
  if (!(stiffness > 0)) throw std::invalid_argument("sphere fit: the energy has neither tension nor bending");
  const CellModel model = fit_model(std::move(mesh), std::move(table), radius, energy);
  const CellPattern pattern(*model.table, true);
  const CellOperator op(model, pattern);
  const int n = model.num_vertices();
  DofGroups groups;
  for (int a = 0; a < n; ++a) groups.vertex_first_dof.push_back(3 * a);
  groups.last.push_back(3 * n);
  SparseLU lu(pattern.pattern(), nested_dissection_ordering(pattern.pattern(), groups));
  Eigen::Matrix3Xd u = start.colwise() - centre;
  u.colwise().normalize();
  const double mu = 1e-2 * stiffness;

  FittedSphere fit{start, 0, 0};
  Newton system = newton_system(op, pattern, fit.positions, fit.pressure, start, u, mu);
  const double initial = system.gradient.norm();
  // Converged when the gradient has fallen by 1e-10, or when it has fallen by 1e-6 and a step
  // no longer lowers it (the floor of round-off in the assembled force, reached at level 5
  // with kappa = 1). Newton's quadratic phase gets there in two to four iterations from the
  // interpolating fit (the moves are O(1e-3) of the radius).
  for (; fit.iterations < 30; ++fit.iterations) {
    const double residual = system.gradient.norm();
    if (residual <= 1e-10 * initial) return fit;
    if (lu.factor(system.hessian.data()) != 0) throw std::runtime_error("sphere fit: singular Newton matrix");
    const Eigen::VectorXd rhs = -system.gradient;
    Eigen::VectorXd step(3 * n + 1);
    lu.solve(rhs.data(), step.data());
    // Backtracking on the gradient's norm, should a first step overshoot.
    bool lowered = false;
    for (double t = 1; t >= 1e-3; t /= 2) {
      Eigen::Matrix3Xd X = fit.positions + t * Eigen::Map<const Eigen::Matrix3Xd>(step.data(), 3, n);
      Newton trial = newton_system(op, pattern, X, fit.pressure + t * step[3 * n], start, u, mu);
      if (trial.gradient.norm() < residual) {
        fit.positions = std::move(X);
        fit.pressure += t * step[3 * n];
        system = std::move(trial);
        lowered = true;
        break;
      }
    }
    if (!lowered) {
      if (residual <= 1e-6 * initial) return fit;
      break;
    }
  }
  char message[160];
  std::snprintf(message, sizeof message,
                "sphere fit: Newton's method did not converge (gradient %.3g of its initial value after %d iterations)",
                system.gradient.norm() / initial, fit.iterations);
  throw std::runtime_error(message);
}

}  // namespace activesurf
