#include "assembly/cell_factory.hpp"

#include "geometry/sphere_fit.hpp"
#include "geometry/surface_integrals.hpp"
#include "mesh/icosphere.hpp"
#include "model/sphere_flow_solution.hpp"

namespace activesurf {

std::vector<double> sample_tension(const CellParameters& p, const BasisTable& table, const Positions& X,
                                   const Eigen::Vector3d& centre, double radius) {
  std::vector<double> gamma(static_cast<std::size_t>(table.num_elements()) * table.num_points(), p.tension);
  if (!p.tension_pattern.empty())
    for_each_surface_point(table, X, [&](int e, int q, const SurfacePoint& sp, double) {
      gamma[static_cast<std::size_t>(e) * table.num_points() + q] =
          pattern_tension(p.tension_pattern, radius, sp.x - centre);
    });
  return gamma;
}

SphereCell make_sphere_cell(int level, double radius, const Eigen::Vector3d& centre, const CellParameters& p) {
  ControlMesh ico = make_icosphere(level);
  auto mesh = std::make_shared<const TriangleMesh>(std::move(ico.mesh));
  Eigen::Matrix3Xd X = fit_sphere(*mesh, ico.positions, radius, centre);
  auto table = std::make_shared<const BasisTable>(*mesh, triangle_rule(p.quadrature_points));

  std::vector<double> gamma = sample_tension(p, *table, X, centre, radius);

  PressureControl pressure = p.pressure;
  if (pressure.constrained && pressure.target_volume == 0) pressure.target_volume = measure_surface(*table, X).volume;
  CellModel model{mesh, table, TensionTerm(*table, std::move(gamma)),
                  BendingTerm(p.kappa, p.spontaneous_curvature), DissipationTerm(p.viscosity, p.friction),
                  pressure};
  return {std::move(model), std::move(X)};
}

}  // namespace activesurf
