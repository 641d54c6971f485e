#pragma once
// Meshes and configurations shared by several tests.
#include <Eigen/Dense>
#include <random>

#include "geometry/sphere_fit.hpp"
#include "mesh/icosphere.hpp"

namespace activesurf::testing {

// Control points of a fitted unit sphere with every coordinate perturbed by up to
// `amplitude` (relative to the radius), so no test passes thanks to symmetry.
inline Eigen::Matrix3Xd perturbed_sphere(const ControlMesh& ico, double amplitude, unsigned seed = 7) {
  Eigen::Matrix3Xd X = fit_sphere(ico.mesh, ico.positions, 1.0);
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> d(-amplitude, amplitude);
  for (Eigen::Index a = 0; a < X.cols(); ++a)
    for (int k = 0; k < 3; ++k) X(k, a) += d(gen);
  return X;
}

// Element coordinates (s1, s2) of corner k of an element.
inline Eigen::Vector2d corner_coordinates(int k) {
  return k == 0 ? Eigen::Vector2d(0, 0) : k == 1 ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
}

}  // namespace activesurf::testing
