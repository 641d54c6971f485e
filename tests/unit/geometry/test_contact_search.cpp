// Neighbour search for adhesion: the k-d tree search equals brute force on random
// configurations, and the skin margin gives a superset bounded by the larger radius.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "geometry/contact_search.hpp"
#include "geometry/sphere_fit.hpp"
#include "mesh/icosphere.hpp"

using namespace activesurf;

TEST(ContactSearch, EqualsBruteForceOnRandomClusters) {
  const ControlMesh ico = make_icosphere(1);
  const BasisTable table(ico.mesh, triangle_rule(3));
  std::mt19937 gen(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 5; ++trial) {
    // Six unit cells in a box where some touch, some overlap slightly, some are far.
    std::vector<Eigen::Matrix3Xd> X;
    for (int c = 0; c < 6; ++c)
      X.push_back(fit_sphere(ico.mesh, ico.positions, 1.0, Eigen::Vector3d(3 * u(gen), 3 * u(gen), 3 * u(gen))));
    std::vector<CellSurface> cells;
    for (const auto& x : X) cells.push_back({&table, x});
    for (double radius : {0.05, 0.2}) {
      const auto fast = find_contact_pairs(cells, radius), slow = find_contact_pairs_brute_force(cells, radius);
      EXPECT_EQ(fast, slow) << "trial " << trial << " radius " << radius;
    }
    // With a skin: everything within the cut-off is found, nothing beyond cut-off + skin.
    const auto inner = find_contact_pairs_brute_force(cells, 0.1), outer = find_contact_pairs_brute_force(cells, 0.15);
    const auto skin = find_contact_pairs(cells, 0.15);
    EXPECT_TRUE(std::includes(skin.begin(), skin.end(), inner.begin(), inner.end()));
    EXPECT_EQ(skin, outer);
  }
}

TEST(ContactSearch, FarApartCellsHaveNoPairs) {
  const ControlMesh ico = make_icosphere(1);
  const BasisTable table(ico.mesh, triangle_rule(3));
  const Eigen::Matrix3Xd A = fit_sphere(ico.mesh, ico.positions, 1.0), B = fit_sphere(ico.mesh, ico.positions, 1.0, Eigen::Vector3d(2.5, 0, 0));
  EXPECT_TRUE(find_contact_pairs({{&table, A}, {&table, B}}, 0.4).empty());
  EXPECT_FALSE(find_contact_pairs({{&table, A}, {&table, B}}, 0.6).empty());
}
