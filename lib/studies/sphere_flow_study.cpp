#include "studies/sphere_flow_study.hpp"

#include "studies/flow_error.hpp"
#include "assembly/flow_solve.hpp"

namespace activesurf {
namespace {

struct FlowOnSphere {
  SphereCell cell;
  std::vector<double> ydot;
};

FlowOnSphere solve(int level, const SphereFlowSetup& s, const std::vector<HarmonicCoefficient>& pattern,
                   SUNContext ctx) {
  CellParameters p;
  p.tension_pattern = pattern;
  p.kappa = s.physics.kappa;
  p.spontaneous_curvature = s.physics.c0;
  p.viscosity = s.physics.eta;
  p.friction = s.physics.xi;
  p.pressure.constrained = false;
  p.pressure.imposed = s.physics.pressure;
  p.quadrature_points = s.quadrature_points;
  p.sphere_fit = s.sphere_fit;
  SphereCell cell = make_sphere_cell(level, s.physics.radius, Eigen::Vector3d::Zero(), p);
  const MechanicsSystem sys({cell.model});
  const std::vector<double> y(cell.positions.data(), cell.positions.data() + cell.positions.size());
  auto flow = solve_instantaneous_flow(sys, 0.0, y, ctx);
  return {std::move(cell), std::move(flow.ydot)};
}

}  // namespace

SphereFlowLevel run_sphere_flow_level(int level, const SphereFlowSetup& setup, SUNContext ctx) {
  std::vector<HarmonicCoefficient> uniform;
  for (const auto& c : setup.physics.tension)
    if (c.A == 0) uniform.push_back(c);
  const FlowOnSphere full = solve(level, setup, setup.physics.tension, ctx);
  const FlowOnSphere base = solve(level, setup, uniform, ctx);

  SphereFlowParameters uniform_physics = setup.physics;
  uniform_physics.tension = uniform;
  const SphereFlowSolution exact(setup.physics), exact_base(uniform_physics);

  const auto& cell = full.cell;
  const int n = cell.model.num_vertices();
  SphereFlowLevel out;
  out.level = level;
  out.positions = cell.positions;
  out.velocities = Eigen::Map<const Eigen::Matrix3Xd>(full.ydot.data(), 3, n);
  out.triangles = cell.model.mesh->triangles();
  for (const auto& e : cell.model.mesh->edges()) out.h += (cell.positions.col(e.v0) - cell.positions.col(e.v1)).norm();
  out.h /= static_cast<double>(cell.model.mesh->edges().size());

  const BasisTable& table = *cell.model.table;
  out.error = relative_l2_velocity_error(table, cell.positions, out.velocities,
                                         [&](const Eigen::Vector3d& x) { return exact.velocity(x); });
  out.low_mode_error = relative_low_mode_velocity_error(
      table, cell.positions, out.velocities, [&](const Eigen::Vector3d& x) { return exact.velocity(x); }, 8);
  const Eigen::Matrix3Xd driven = out.velocities - Eigen::Map<const Eigen::Matrix3Xd>(base.ydot.data(), 3, n);
  out.gradient_error = relative_l2_velocity_error(table, cell.positions, driven, [&](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(exact.velocity(x) - exact_base.velocity(x));
  });
  return out;
}

}  // namespace activesurf
