#include "studies/sphere_flow_study.hpp"

#include "studies/flow_error.hpp"
#include "assembly/flow_solve.hpp"

namespace activesurf {
namespace {

// The cell's parameters with tension `pattern` (tension zero where the pattern has no term).
CellParameters cell_parameters(const SphereFlowSetup& s, const std::vector<HarmonicCoefficient>& pattern) {
  CellParameters p;
  p.tension = 0;
  p.tension_pattern = pattern;
  p.kappa = s.physics.kappa;
  p.spontaneous_curvature = s.physics.c0;
  p.viscosity = s.physics.eta;
  p.friction = s.physics.xi;
  p.pressure.constrained = false;
  p.pressure.imposed = s.physics.pressure;
  p.quadrature_points = s.quadrature_points;
  p.sphere_fit = s.sphere_fit;
  return p;
}

std::vector<double> instantaneous_flow(const SphereCell& cell, SUNContext ctx) {
  const MechanicsSystem sys({cell.model});
  const std::vector<double> y(cell.positions.data(), cell.positions.data() + cell.positions.size());
  return solve_instantaneous_flow(sys, 0.0, y, ctx).ydot;
}

}  // namespace

SphereFlowLevel run_sphere_flow_level(int level, const SphereFlowSetup& setup, SUNContext ctx) {
  const std::vector<HarmonicCoefficient> uniform = uniform_part(setup.physics.tension);
  const SphereCell cell = make_sphere_cell(level, setup.physics.radius, Eigen::Vector3d::Zero(),
                                          cell_parameters(setup, setup.physics.tension));
  const std::vector<double> full_ydot = instantaneous_flow(cell, ctx);
  // The uniform part's flow on the same control points: every sphere fit depends on the
  // pattern's uniform part only, so a cell built for it would be fitted to the same points.
  SphereCell base = cell;
  base.model.tension = TensionTerm(*cell.model.table, sample_tension(cell_parameters(setup, uniform), *cell.model.table,
                                                                     cell.positions, Eigen::Vector3d::Zero(),
                                                                     setup.physics.radius));
  const std::vector<double> base_ydot = instantaneous_flow(base, ctx);

  SphereFlowParameters uniform_physics = setup.physics;
  uniform_physics.tension = uniform;
  const SphereFlowSolution exact(setup.physics), exact_base(uniform_physics);

  const int n = cell.model.num_vertices();
  SphereFlowLevel out;
  out.level = level;
  out.positions = cell.positions;
  out.velocities = Eigen::Map<const Eigen::Matrix3Xd>(full_ydot.data(), 3, n);
  out.triangles = cell.model.mesh->triangles();
  for (const auto& e : cell.model.mesh->edges()) out.h += (cell.positions.col(e.v0) - cell.positions.col(e.v1)).norm();
  out.h /= static_cast<double>(cell.model.mesh->edges().size());

  const BasisTable& table = *cell.model.table;
  out.error = relative_l2_velocity_error(table, cell.positions, out.velocities,
                                         [&](const Eigen::Vector3d& x) { return exact.velocity(x); });
  out.low_mode_error = relative_low_mode_velocity_error(
      table, cell.positions, out.velocities, [&](const Eigen::Vector3d& x) { return exact.velocity(x); }, 8);
  const Eigen::Matrix3Xd driven = out.velocities - Eigen::Map<const Eigen::Matrix3Xd>(base_ydot.data(), 3, n);
  out.gradient_error = relative_l2_velocity_error(table, cell.positions, driven, [&](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(exact.velocity(x) - exact_base.velocity(x));
  });
  return out;
}

}  // namespace activesurf
