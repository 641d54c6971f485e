#pragma once
// Cells for the benchmarks. Clusters: fitted unit spheres, volume-constrained, bending and friction
// as in the doublet scenario, adhering with l~ = width, r_min = 3 l, D~ = 0.1, centred on
// lattice points 2 + d* apart (the optimal gap).
#include <cmath>
#include <numbers>
#include <vector>

#include "assembly/cell_factory.hpp"
#include "assembly/mechanics_system.hpp"
#include "subdivision/quadrature.hpp"

namespace bench {

struct Cluster {
  std::unique_ptr<activesurf::MechanicsSystem> system;
  std::vector<double> y, yp;
};

inline Cluster make_cluster(const std::vector<Eigen::Vector3d>& lattice, int level, double width, int subdivisions) {
  using namespace activesurf;
  const double r_min = 3 * width;
  const AdhesionPotential phi(0.1 / (r_min * width), width, r_min);
  CellParameters p;
  p.kappa = 0.01;
  p.friction = 1e-3;
  Cluster c;
  c.system = std::make_unique<MechanicsSystem>(
      AdhesionModel{AdhesionTerm(phi), subdivided_rule(triangle_rule(12), subdivisions), width});
  for (const auto& x : lattice) {
    const SphereCell cell = make_sphere_cell(level, 1.0, (2 + phi.equilibrium_separation()) * x, p);
    c.system->add_cell(cell.model);
    c.y.insert(c.y.end(), cell.positions.data(), cell.positions.data() + cell.positions.size());
    c.y.push_back(2.0);  // pressure
  }
  c.yp.assign(c.y.size(), 0.01);
  return c;
}

// One cell of the single-cell benchmarks: a tension pattern, bending with spontaneous
// curvature, friction, volume constrained.
inline activesurf::CellParameters patterned_cell_parameters() {
  activesurf::CellParameters p;
  p.tension_pattern = {{0, 0, 2 * std::sqrt(std::numbers::pi)}, {2, 1, 0.25}, {3, -2, 0.44}};
  p.kappa = 0.1;
  p.spontaneous_curvature = 1.0;
  p.friction = 4.0;
  return p;
}

// n = 2 (a doublet along x), 8 (2 x 2 x 2) or 27 (3 x 3 x 3) lattice points.
inline std::vector<Eigen::Vector3d> cubic_lattice(int n) {
  const int side = n == 2 ? 2 : (n == 8 ? 2 : 3);
  std::vector<Eigen::Vector3d> lattice;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < (n == 2 ? 1 : side); ++j)
      for (int k = 0; k < (n == 2 ? 1 : side); ++k) lattice.emplace_back(i, j, k);
  return lattice;
}

}  // namespace bench
