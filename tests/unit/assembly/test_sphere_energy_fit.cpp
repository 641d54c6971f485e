// The sphere fitted to an energy (assembly/sphere_energy_fit.hpp): small moves, the sphere's
// volume, and what it is for — a discrete force that a uniform pressure balances, where the
// limit-point interpolation leaves the bending force almost entirely unbalanced.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "assembly/cell_factory.hpp"
#include "assembly/cell_operator.hpp"
#include "assembly/cell_pattern.hpp"
#include "assembly/sphere_energy_fit.hpp"
#include "geometry/surface_integrals.hpp"

using namespace activesurf;

namespace {

SphereCell sphere(int level, SphereFit fit, double radius, const Eigen::Vector3d& centre, double tension, double kappa,
                  double c0) {
  CellParameters p;
  p.tension = tension;
  p.kappa = kappa;
  p.spontaneous_curvature = c0;
  p.pressure.constrained = false;
  p.sphere_fit = fit;
  return make_sphere_cell(level, radius, centre, p);
}

// The force dE/dX - P dV/dX of the cell's energy terms at its positions, for imposed P.
Eigen::VectorXd force(SphereCell c, double pressure, bool energy) {
  if (!energy) c.model.tension = TensionTerm(*c.model.table, 0.0), c.model.bending = BendingTerm(0.0, 0.0);
  c.model.pressure.imposed = pressure;
  const CellPattern pattern(*c.model.table, false);
  const CellOperator op(c.model, pattern);
  const int n = c.model.num_vertices();
  std::vector<double> y(c.positions.data(), c.positions.data() + 3 * n), ydot(3 * n, 0.0), F(3 * n);
  const DissipationTerm none(1, 0);
  CellRequest r;
  r.y = y.data(), r.ydot = ydot.data(), r.dissipation = &none, r.F = F.data();
  op.evaluate(r);
  return Eigen::Map<Eigen::VectorXd>(F.data(), 3 * n);
}

// What is left of the energy's force once the best uniform pressure balances it, relative to
// the force of the energy's natural pressure scale (gamma + kappa / R^2) / R (all three
// components of every control point; the force of a sphere of zero bending energy is 0).
double unbalanced(const SphereCell& c, double stiffness_over_radius) {
  const Eigen::VectorXd f = force(c, 0.0, true);
  const Eigen::VectorXd volume = force(c, 1.0, false);  // -dV/dX per unit pressure
  const double P = -f.dot(volume) / volume.squaredNorm();
  return (f + P * volume).norm() / (stiffness_over_radius * volume.norm());
}

double largest_move(const SphereCell& a, const SphereCell& b) {
  return (a.positions - b.positions).colwise().norm().maxCoeff();
}

}  // namespace

TEST(SphereFit, CurvatureFitBalancesTheBendingForceAtTheSpheresVolumeWithSmallMoves) {
  const double radius = 1.3;
  const Eigen::Vector3d centre(0.2, -0.1, 0.4);
  std::vector<double> moves;
  for (int level = 2; level <= 3; ++level) {
    // C0 = H0: the sphere is the minimum, of zero energy, of the functional the fit uses.
    const SphereCell interpolated = sphere(level, SphereFit::limit_points, radius, centre, 0, 1, 2 / radius);
    const SphereCell fitted = sphere(level, SphereFit::curvature, radius, centre, 0, 1, 2 / radius);
    const double scale = 1 / (radius * radius * radius);
    const double before = unbalanced(interpolated, scale), after = unbalanced(fitted, scale);
    moves.push_back(largest_move(fitted, interpolated) / radius);
    std::printf("level %d: unbalanced bending force %.3e (limit points) -> %.3e (curvature fit), largest move %.2e\n",
                level, before, after, moves.back());
    EXPECT_GT(before, 1e-3) << "level " << level;  // the defect the fit is for
    EXPECT_LT(after, 1e-2 * before) << "level " << level;
    const double volume = 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3);
    EXPECT_NEAR(measure_surface(*fitted.model.table, fitted.positions).volume / volume, 1.0, 1e-10);
  }
  // The surface moves by a fraction of a percent of the radius (measured 1.5e-3, 1.9e-3).
  EXPECT_LT(*std::max_element(moves.begin(), moves.end()), 5e-3);
}

TEST(SphereFit, EquilibriumFitBalancesTensionAndBendingOfAnySpontaneousCurvature) {
  const Eigen::Vector3d centre(-0.3, 0.0, 0.1);
  for (int level = 2; level <= 3; ++level) {
    for (const double c0 : {0.0, 1.0}) {
      const SphereCell interpolated = sphere(level, SphereFit::limit_points, 1.0, centre, 1.0, 0.5, c0);
      const SphereCell curvature = sphere(level, SphereFit::curvature, 1.0, centre, 1.0, 0.5, c0);
      const SphereCell equilibrium = sphere(level, SphereFit::equilibrium, 1.0, centre, 1.0, 0.5, c0);
      const double scale = 1.0 + 0.5;  // (gamma + kappa / R^2) / R
      const double before = unbalanced(interpolated, scale), after = unbalanced(equilibrium, scale);
      std::printf("level %d, C0 %.0f: unbalanced force %.3e (limit points), %.3e (curvature), %.3e (equilibrium)\n",
                  level, c0, before, unbalanced(curvature, scale), after);
      EXPECT_LT(after, 1e-2 * before) << "level " << level << ", C0 " << c0;
    }
  }
}

// A tension pattern's sphere is that of its uniform part, c_00 Y_0^0 / R (zero without an
// A = 0 term), never the cell's unused uniform tension.
TEST(SphereFit, APatternedCellIsFittedToItsMeanTension) {
  const double radius = 1.2, y00 = 1 / (2 * std::sqrt(std::numbers::pi));
  const Eigen::Vector3d centre(0.1, 0.2, -0.3);
  auto patterned = [&](std::vector<HarmonicCoefficient> pattern) {
    CellParameters p;
    p.tension = 1.0;  // ignored where there is a pattern
    p.tension_pattern = std::move(pattern);
    p.kappa = 0.5;
    p.pressure.constrained = false;
    p.sphere_fit = SphereFit::equilibrium;
    return make_sphere_cell(2, radius, centre, p);
  };
  const double mean = 0.3;
  const SphereCell with_mean = patterned({{0, 0, mean * radius / y00}, {2, 1, 0.2}});
  const SphereCell without_mean = patterned({{2, 1, 0.2}});
  const SphereCell uniform = sphere(2, SphereFit::equilibrium, radius, centre, mean, 0.5, 0);
  const SphereCell bending_only = sphere(2, SphereFit::equilibrium, radius, centre, 0.0, 0.5, 0);
  EXPECT_LT(largest_move(with_mean, uniform), 1e-12);
  EXPECT_LT(largest_move(without_mean, bending_only), 1e-12);
  // The two fits differ (so the comparison above can tell the tensions apart).
  EXPECT_GT(largest_move(uniform, bending_only), 1e-6);
}

TEST(SphereFit, AnEnergyWithoutTensionOrBendingIsRefused) {
  EXPECT_THROW(sphere(1, SphereFit::equilibrium, 1.0, Eigen::Vector3d::Zero(), 0, 0, 0), std::invalid_argument);
}
