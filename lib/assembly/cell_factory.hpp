#pragma once
#include <functional>
#include <string>
#include <vector>

#include "assembly/cell_model.hpp"
#include "geometry/surface_point.hpp"
#include "model/spherical_harmonics.hpp"

namespace activesurf {

// An energy term of a program's own (docs/extending.md), as the cell's parameters carry it:
// its name (for messages) and how to build it for a cell's quadrature table. It is built
// again whenever the cell gets a new control mesh (remeshing, restart), so data per
// quadrature point must be derived from the table it is given.
struct ExtraTerm {
  using Maker = std::function<std::shared_ptr<const PointTerm>(const BasisTable&)>;
  std::string name;
  Maker make;
};

// How a sphere's control points are found: its limit surface through points of the sphere
// (fit_sphere); moved to the discrete surface a uniform pressure balances under the mean
// curvature functional int (H - 2 / radius)^2 alone (curvature: geometry only) or under the
// cell's own uniform tension and bending (equilibrium: the sphere at rest, as the model sees
// it). Both remove the spurious bending flow of the valence-5 vertices (assembly/sphere_energy_fit.hpp).
enum class SphereFit { limit_points, curvature, equilibrium };
// The fit named as in the scenarios (limit_points, curvature, equilibrium); throws
// std::invalid_argument naming the choices otherwise.
SphereFit sphere_fit_named(const std::string& name);

// Physical parameters of one cell (units: any consistent set; the drivers use the paper's
// nondimensionalisation, docs/yaml-reference.md).
struct CellParameters {
  double tension = 1;                               // uniform gamma, used when the pattern is empty
  std::vector<HarmonicCoefficient> tension_pattern; // gamma = sum c_Aa Y_A^a / radius on the initial sphere
  double kappa = 0, spontaneous_curvature = 0;
  double viscosity = 1, friction = 0;
  PressureControl pressure;                         // target_volume 0 means "the initial volume"
  int quadrature_points = 6;
  std::vector<ExtraTerm> extra_terms;
  SphereFit sphere_fit = SphereFit::limit_points;   // used by make_sphere_cell
  // The factor the caller scales the built sphere by afterwards (a scenario builds every cell
  // on the unit sphere): the equilibrium fit balances the energy at that size, i.e. bending
  // kappa / scale^2 and spontaneous curvature C0 scale on the unit sphere.
  double sphere_fit_scale = 1;
};

struct SphereCell {
  CellModel model;
  Eigen::Matrix3Xd positions;
};

// Tension at every quadrature point of `table` on the surface X: the pattern evaluated in
// the direction of each point from `centre` (harmonics scaled by 1 / radius, see
// pattern_tension, model/spherical_harmonics.hpp), or the uniform tension when there is no pattern.
std::vector<double> sample_tension(const CellParameters& p, const BasisTable& table, const Positions& X,
                                   const Eigen::Vector3d& centre, double radius);

// A cell on the control mesh `mesh` (any closed Loop mesh: an icosphere, a remeshed surface):
// its quadrature table, the uniform tension, bending, dissipation and pressure control of `p`
// (a tension pattern is sampled by the caller, who knows the material coordinates; a zero
// target volume is left for the caller too).
CellModel make_cell_on_mesh(std::shared_ptr<const TriangleMesh> mesh, const CellParameters& p);

// A cell whose limit surface is fitted to the sphere |x - centre| = radius on an icosphere
// of the given level. A tension pattern is sampled at the quadrature points of that initial
// sphere and then carried with the material points.
SphereCell make_sphere_cell(int level, double radius, const Eigen::Vector3d& centre, const CellParameters& p);

}  // namespace activesurf
