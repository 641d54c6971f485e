#include "assembly/cell_factory.hpp"

#include <map>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "assembly/sphere_energy_fit.hpp"
#include "geometry/sphere_fit.hpp"
#include "geometry/surface_integrals.hpp"
#include "mesh/icosphere.hpp"
#include "model/spherical_harmonics.hpp"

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

SphereFit sphere_fit_named(const std::string& name) {
  if (name == "limit_points") return SphereFit::limit_points;
  if (name == "curvature") return SphereFit::curvature;
  if (name == "equilibrium") return SphereFit::equilibrium;
  throw std::invalid_argument("must be limit_points, curvature or equilibrium, got '" + name + "'");
}

namespace {

// The energy whose discrete equilibrium the sphere is fitted to (SphereFit).
SphereEnergy sphere_energy(const CellParameters& p, double radius) {
  if (p.sphere_fit == SphereFit::curvature) return {0.0, 1.0, 2.0 / radius};
  // At scale s the energy gamma A + kappa W(C0) is s^2 (gamma A + kappa / s^2 W(C0 s)) of
  // the unscaled surface (W, the Helfrich integral, is invariant under scaling for C0 = 0).
  const double s = p.sphere_fit_scale, kappa = p.kappa / (s * s), c0 = p.spontaneous_curvature * s;
  if (p.tension_pattern.empty()) return {p.tension, kappa, c0};
  // A pattern's uniform part (zero without an A = 0 term): the sphere of the mean tension.
  return {uniform_tension(p.tension_pattern, radius), kappa, c0};
}

// The icosphere of a level and its basis table for a quadrature rule, shared by every sphere
// cell built from them while any of them lives. Both are immutable; without sharing a sheet
// of 36 cells holds 36 copies of the same tables, and 36 more of the adhesion's interaction
// table, which MechanicsSystem caches per mesh object.
struct SharedIcosphere {
  std::shared_ptr<const TriangleMesh> mesh;
  std::shared_ptr<const BasisTable> table;
  Eigen::Matrix3Xd positions;
};

SharedIcosphere shared_icosphere(int level, int quadrature_points) {
  struct Entry {
    std::weak_ptr<const TriangleMesh> mesh;
    std::weak_ptr<const BasisTable> table;
    Eigen::Matrix3Xd positions;
  };
  static std::mutex guard;
  static std::map<std::pair<int, int>, Entry> cache;
  const std::lock_guard<std::mutex> lock(guard);
  Entry& entry = cache[{level, quadrature_points}];
  SharedIcosphere out{entry.mesh.lock(), entry.table.lock(), entry.positions};
  if (!out.mesh || !out.table) {
    ControlMesh ico = make_icosphere(level);
    out.mesh = std::make_shared<const TriangleMesh>(std::move(ico.mesh));
    out.table = std::make_shared<const BasisTable>(*out.mesh, triangle_rule(quadrature_points));
    out.positions = std::move(ico.positions);
    entry = {out.mesh, out.table, out.positions};
  }
  return out;
}

CellModel make_cell_on_table(std::shared_ptr<const TriangleMesh> mesh, std::shared_ptr<const BasisTable> table,
                             const CellParameters& p) {
  TensionTerm tension(*table, p.tension);
  std::vector<std::shared_ptr<const PointTerm>> extra;
  for (const ExtraTerm& term : p.extra_terms) extra.push_back(term.make(*table));
  return CellModel{std::move(mesh), std::move(table), std::move(tension), BendingTerm(p.kappa, p.spontaneous_curvature),
                   DissipationTerm(p.viscosity, p.friction), p.pressure, std::move(extra)};
}

}  // namespace

CellModel make_cell_on_mesh(std::shared_ptr<const TriangleMesh> mesh, const CellParameters& p) {
  auto table = std::make_shared<const BasisTable>(*mesh, triangle_rule(p.quadrature_points));
  return make_cell_on_table(std::move(mesh), std::move(table), p);
}

SphereCell make_sphere_cell(int level, double radius, const Eigen::Vector3d& centre, const CellParameters& p) {
  SharedIcosphere ico = shared_icosphere(level, p.quadrature_points);
  CellModel model = make_cell_on_table(std::move(ico.mesh), std::move(ico.table), p);
  Eigen::Matrix3Xd X = fit_sphere(*model.mesh, ico.positions, radius, centre);
  if (p.sphere_fit != SphereFit::limit_points)
    X = fit_sphere_to_energy(model.mesh, model.table, X, radius, centre, sphere_energy(p, radius)).positions;
  if (!p.tension_pattern.empty()) model.tension = TensionTerm(*model.table, sample_tension(p, *model.table, X, centre, radius));
  PressureControl& pressure = model.pressure;
  if (pressure.constrained && pressure.target_volume == 0) pressure.target_volume = measure_surface(*model.table, X).volume;
  return {std::move(model), std::move(X)};
}

}  // namespace activesurf
