#pragma once
// Meshes and configurations shared by several tests.
#include <Eigen/Dense>
#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "geometry/sphere_fit.hpp"
#include "geometry/surface_integrals.hpp"
#include "mesh/icosphere.hpp"
#include "subdivision/quadrature.hpp"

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

// A 3 x n matrix of uniform values in [-1, 1] from its own seed: unlike Eigen's Random (the
// process-wide std::rand), the same whatever tests ran before or were filtered out.
inline Eigen::Matrix3Xd seeded_random(Eigen::Index n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> d(-1, 1);
  Eigen::Matrix3Xd M(3, n);
  for (Eigen::Index a = 0; a < n; ++a)
    for (int k = 0; k < 3; ++k) M(k, a) = d(gen);
  return M;
}

// Points uniformly distributed in the reference triangle.
inline std::vector<Eigen::Vector2d> random_points(int n, unsigned seed = 11) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> d(0, 1);
  std::vector<Eigen::Vector2d> pts;
  while (static_cast<int>(pts.size()) < n) {
    Eigen::Vector2d s(d(gen), d(gen));
    if (s.sum() <= 1) pts.push_back(s);
  }
  return pts;
}

// The first element whose three corners are all regular (regular = true) or not.
inline int first_element(const TriangleMesh& m, bool regular) {
  for (int t = 0; t < m.num_triangles(); ++t) {
    const auto& tri = m.triangle(t);
    if ((m.is_regular(tri[0]) && m.is_regular(tri[1]) && m.is_regular(tri[2])) == regular) return t;
  }
  return -1;
}

// Element coordinates (s1, s2) of corner k of an element.
inline Eigen::Vector2d corner_coordinates(int k) {
  return k == 0 ? Eigen::Vector2d(0, 0) : k == 1 ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
}

// The volume enclosed by a control mesh's limit surface (6-point rule on every element).
inline double enclosed_volume(const TriangleMesh& mesh, const Positions& X) {
  return measure_surface(BasisTable(mesh, triangle_rule(6)), X).volume;
}

// The smallest and largest valence of a mesh.
inline std::pair<int, int> valence_range(const TriangleMesh& mesh) {
  std::pair<int, int> r{mesh.valence(0), mesh.valence(0)};
  for (int v = 1; v < mesh.num_vertices(); ++v)
    r = {std::min(r.first, mesh.valence(v)), std::max(r.second, mesh.valence(v))};
  return r;
}

}  // namespace activesurf::testing
