// Neighbour search for adhesion: the k-d tree search equals brute force on random
// configurations, and the skin margin gives a superset bounded by the larger radius. The
// search of a cell's own surface finds only where it folds onto itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "geometry/contact_search.hpp"
#include "geometry/self_contact_search.hpp"
#include "geometry/sphere_fit.hpp"
#include "mesh/icosphere.hpp"

using namespace activesurf;

TEST(ContactSearch, EqualsBruteForceOnRandomClusters) {
  const ControlMesh ico = make_icosphere(1);
  const BasisTable table(ico.mesh, triangle_rule(3));
  std::mt19937 gen(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 5; ++trial) {
    // Six unit cells along a jittered chain, neighbours 1.9-2.2 apart (some overlap slightly,
    // some touch, some are just out of reach), and one far away: every trial has pairs to find.
    std::vector<Eigen::Matrix3Xd> X;
    for (int c = 0; c < 5; ++c)
      X.push_back(fit_sphere(ico.mesh, ico.positions, 1.0,
                             Eigen::Vector3d(c * (2.05 + 0.15 * u(gen)), 0.3 * u(gen), 0.3 * u(gen))));
    X.push_back(fit_sphere(ico.mesh, ico.positions, 1.0, Eigen::Vector3d(0, 6 + u(gen), 0)));
    std::vector<CellSurface> cells;
    for (const auto& x : X) cells.push_back({&table, x});
    for (double radius : {0.05, 0.2}) {
      const auto fast = find_contact_pairs(cells, radius), slow = find_contact_pairs_brute_force(cells, radius);
      EXPECT_EQ(fast, slow) << "trial " << trial << " radius " << radius;
      if (radius == 0.2) {
        EXPECT_FALSE(slow.empty()) << "trial " << trial << ": no pairs to compare";
      }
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

TEST(SelfContactSearch, ASphereDoesNotTouchItselfWithinItsCurvature) {
  // Points of the unit sphere more than s apart along it are 2 sin(s / 2) apart in space:
  // with the exclusion 0.6, none is within 0.5 (2 sin 0.3 = 0.59); at 0.8 some are.
  const ControlMesh ico = make_icosphere(2);
  const BasisTable table(ico.mesh, triangle_rule(6));
  const Eigen::Matrix3Xd X = fit_sphere(ico.mesh, ico.positions, 1.0);
  EXPECT_TRUE(find_self_contact_pairs(0, {&table, X}, ico.mesh, 0.5, 0.6).empty());
  EXPECT_FALSE(find_self_contact_pairs(0, {&table, X}, ico.mesh, 0.8, 0.6).empty());
}

TEST(SelfContactSearch, AFlattenedCellTouchesItselfAcrossItsFacesOnlyAndEqualsBruteForce) {
  // A pancake 0.16 thick: its two faces are within 0.3 of each other, its rim is not.
  const ControlMesh ico = make_icosphere(2);
  const BasisTable table(ico.mesh, triangle_rule(6));
  const Eigen::Matrix3Xd X = Eigen::Vector3d(1, 1, 0.08).asDiagonal() * fit_sphere(ico.mesh, ico.positions, 1.0);
  for (double radius : {0.2, 0.35}) {
    const auto fast = find_self_contact_pairs(3, {&table, X}, ico.mesh, radius, 0.6);
    EXPECT_EQ(fast, find_self_contact_pairs_brute_force(3, {&table, X}, ico.mesh, radius, 0.6)) << radius;
    ASSERT_FALSE(fast.empty()) << radius;
    auto height = [&](int e) {
      double z = 0;
      for (int v : ico.mesh.triangle(e)) z += X(2, v);
      return z;
    };
    for (const auto& p : fast) {
      EXPECT_EQ(p.cell_i, 3);
      EXPECT_EQ(p.cell_j, 3);
      EXPECT_LT(p.element_i, p.element_j);
      EXPECT_LT(height(p.element_i) * height(p.element_j), 0) << p.element_i << " " << p.element_j;  // opposite faces
    }
  }
  // Without the exclusion along the surface, neighbours of one face would be kept too.
  const auto all = find_self_contact_pairs(3, {&table, X}, ico.mesh, 0.35, 0.0);
  EXPECT_GT(all.size(), find_self_contact_pairs(3, {&table, X}, ico.mesh, 0.35, 0.6).size());
}
