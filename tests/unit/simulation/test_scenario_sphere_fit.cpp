// cells[].sphere_fit: a scenario builds every cell on the unit sphere and scales it to its
// radius, so the equilibrium fit must balance the energy at that radius (bending and
// spontaneous curvature rescaled); the result is the sphere fitted at that radius directly.
#include <gtest/gtest.h>

#include <fstream>

#include "simulation/scenario.hpp"

using namespace activesurf;

TEST(ScenarioSphereFit, ACellFittedOnTheUnitSphereAndScaledIsTheSphereFittedAtItsRadius) {
  const double radius = 1.5;
  const Eigen::Vector3d centre(0.5, -0.25, 1.0);
  const std::string path = ::testing::TempDir() + "scenario_sphere_fit.yaml";
  std::ofstream(path) << "time: {end: 1, output_interval: 0.5}\nintegrator: {method: ida}\n"
                      << "cells:\n  - {center: [0.5, -0.25, 1.0], radius: 1.5, level: 2, tension: 1, viscosity: 1,"
                      << " friction: 0.1, bending_modulus: 1.0, spontaneous_curvature: 0.5, sphere_fit: equilibrium}\n";
  const Scenario scenario = read_scenario(path);
  const BuiltSystem built = build_system(scenario);
  const int n = built.system->cell(0).num_vertices();
  const Eigen::Map<const Eigen::Matrix3Xd> in_scenario(built.y0.data(), 3, n);

  CellParameters p;
  p.tension = 1.0, p.kappa = 1.0, p.spontaneous_curvature = 0.5, p.sphere_fit = SphereFit::equilibrium;
  p.quadrature_points = scenario.cells[0].parameters.quadrature_points;  // the same discrete energy
  // Fitted about the origin and moved, as the scenario places every cell. (A fit about
  // another centre differs by ~1e-3, measured: likely the quadrature's int n dS, not exactly
  // zero, makes the discrete volume's gradient depend on the origin, and the weak tangential
  // spring lets that move the points.)
  const Eigen::Matrix3Xd direct =
      make_sphere_cell(2, radius, Eigen::Vector3d::Zero(), p).positions.colwise() + centre;
  const double gap = (in_scenario - direct).colwise().norm().maxCoeff();
  // The same sphere ignoring the scale: the unit sphere's equilibrium (relatively 2.25 times
  // more bending, C0 not scaled), scaled. It differs, so the comparison above can tell.
  p.sphere_fit_scale = 1.0;  // (the default)
  const Eigen::Matrix3Xd unscaled =
      (radius * make_sphere_cell(2, 1.0, Eigen::Vector3d::Zero(), p).positions).colwise() + centre;
  const double unscaled_gap = (unscaled - direct).colwise().norm().maxCoeff();
  std::printf("largest distance from the directly fitted sphere: %.2e (scaled fit), %.2e (scale ignored)\n", gap,
              unscaled_gap);
  EXPECT_LT(gap, 1e-10 * radius);
  EXPECT_GT(unscaled_gap, 100 * gap);
}
