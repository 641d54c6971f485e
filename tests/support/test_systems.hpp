#pragma once
// Small mechanics systems shared by several tests: cells on fitted spheres, optionally
// adhering, with their state vectors.
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "assembly/cell_factory.hpp"
#include "assembly/mechanics_system.hpp"

namespace activesurf::testing {

struct TestSystem {
  std::unique_ptr<MechanicsSystem> system;
  std::vector<double> y, yp;  // positions (+ pressures), and a smooth non-zero velocity field
};

// The adhesion of the test systems: a Morse potential (D, l, r_min) = (0.5, 0.1, 0.3), a
// 6-point interaction rule and skin 0.05.
inline AdhesionModel test_adhesion_model() {
  return AdhesionModel{AdhesionTerm(AdhesionPotential(0.5, 0.1, 0.3)), triangle_rule(6), 0.05};
}

// Unit cells of the given level centred at `centres`, bending, friction and volume
// constraint on; with `adhesion`, a Morse potential (D, l, r_min) = (0.5, 0.1, 0.3) and a 6-point
// interaction rule. Control points are perturbed (seeded) so that no symmetry helps a test.
inline TestSystem make_test_system(const std::vector<Eigen::Vector3d>& centres, int level, bool adhesion,
                                   double perturbation = 0.02, unsigned seed = 5) {
  CellParameters p;
  p.kappa = 0.05;
  p.spontaneous_curvature = 0.3;
  p.friction = 0.2;
  p.tension_pattern = {{0, 0, 3.5}, {2, 1, 0.3}};
  std::optional<AdhesionModel> a;
  if (adhesion) a = test_adhesion_model();
  TestSystem t;
  t.system = std::make_unique<MechanicsSystem>(a);
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> d(-perturbation, perturbation);
  for (const auto& c : centres) {
    SphereCell cell = make_sphere_cell(level, 1.0, c, p);
    for (Eigen::Index i = 0; i < cell.positions.size(); ++i) cell.positions.data()[i] += d(gen);
    t.y.insert(t.y.end(), cell.positions.data(), cell.positions.data() + cell.positions.size());
    t.y.push_back(1.3);
    t.system->add_cell(cell.model);
  }
  t.system->update_contacts(t.y.data(), true);
  t.yp.resize(t.y.size());
  for (std::size_t i = 0; i < t.y.size(); ++i) t.yp[i] = 0.1 * std::cos(0.7 * static_cast<double>(i));
  return t;
}

// Dense copy of CSR values.
inline Eigen::MatrixXd dense(const SparsePattern& p, const std::vector<double>& values) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(p.size, p.size);
  for (int r = 0; r < p.size; ++r)
    for (auto k = p.row_ptr[r]; k < p.row_ptr[r + 1]; ++k) A(r, p.cols[k]) = values[k];
  return A;
}

}  // namespace activesurf::testing
