// Division as an event of the run (paper Sec. 3.4): cells divide at the end of their cycle,
// the daughters replace the mother in the layout, the output and the restart.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "io/trajectory_file.hpp"
#include "simulation/simulation.hpp"

using namespace activesurf;

namespace {
constexpr double kSeparation = 0.2;

// `cells` spheres far apart, level 1, with the adhesion that keeps sister cells apart (D~ =
// 0.1 at l~ = 0.1; the interaction quadrature subdivided for the coarse mesh).
Scenario dividing_cells(const std::string& name, int cells, double t_end, const std::string& growth) {
  const std::string path = ::testing::TempDir() + name + ".yaml";
  {
    std::ofstream out(path);
    out << "time: {end: " << t_end << ", output_interval: 0.25}\n"
        << "integrator: {method: ida, relative_tolerance: 1.0e-7, absolute_tolerance: 1.0e-9}\n"
        << "adhesion: {depth: 3.3333333333333335, width: 0.1, r_min: 0.3, skin: 0.1, quadrature_subdivisions: 1}\n"
        << "growth: {cycle_time: 1.0, separation: " << kSeparation << growth << "}\ncells:\n";
    for (int c = 0; c < cells; ++c)
      out << "  - {center: [" << 5 * c << ", 0, 0], radius: 1.0, level: 1, tension: 1.0, viscosity: 1.0,"
          << " friction: 0.3, volume_relaxation_time: 0.05}\n";
  }
  Scenario s = read_scenario(path);
  s.output = ::testing::TempDir() + name + ".h5";
  return s;
}
}  // namespace

// Four cells of one cycle time divide together at t = 1: eight daughters with ids 4..11 in
// the mothers' order, each knowing her mother, birth time and generation, in the simulation
// and in the file; each division loses the slab between the daughters, and from birth each
// daughter's volume grows as V_b (1 + (t - t_b) / t_D).
TEST(DivisionRun, FourSynchronousDivisionsGiveEightCellsWithTheirLineage) {
  const Scenario s = dividing_cells("four_divide", 4, 1.25, "");
  Simulation sim(s);
  const auto outcome = sim.run();
  ASSERT_EQ(outcome.status, Simulation::Outcome::reached_end) << outcome.message;
  ASSERT_EQ(sim.divisions().size(), 1u);
  const DivisionRecord& event = sim.divisions()[0];
  EXPECT_EQ(event.time, 1.0);
  ASSERT_EQ(event.divisions.size(), 4u);
  for (int m = 0; m < 4; ++m) {
    const auto& d = event.divisions[m];
    EXPECT_EQ(d.mother, m);
    EXPECT_EQ(d.daughters[0], 4 + 2 * m);
    EXPECT_EQ(d.daughters[1], 5 + 2 * m);
    const double lost = d.mother_volume - d.daughter_volumes[0] - d.daughter_volumes[1];
    // At least the slab: the daughters' fitted halves round the cut's rim, which only takes
    // volume away; more by the daughters' discretisation error, which falls with the level
    // (41 % at level 1, 27 % at 2, 7 % at 3: test_division.cpp; measured here 35-42 % for the
    // four random planes). The upper bound is that measured error's, a regression guard.
    const double ratio = lost / (d.cross_section * kSeparation);
    std::printf("division of cell %d: lost %.6g = %.4f x cross-section x separation\n", m, lost, ratio);
    EXPECT_GT(ratio, 1.0) << "division of cell " << m;
    EXPECT_LT(ratio, 1.5) << "division of cell " << m;
  }
  EXPECT_EQ(trajectory_frame_count(s.output), 6);
  const TrajectoryFrame before = read_trajectory_frame(s.output, 3), born = read_trajectory_frame(s.output, 4),
                        last = read_trajectory_frame(s.output, -1);
  ASSERT_EQ(before.cells.size(), 4u);
  ASSERT_EQ(born.cells.size(), 8u);
  ASSERT_EQ(last.cells.size(), 8u);
  for (int k = 0; k < 8; ++k) {
    const CellFrame& c = last.cells[k];
    EXPECT_EQ(c.id, 4 + k);
    EXPECT_EQ(c.lineage.parent, k / 2);
    EXPECT_EQ(c.lineage.generation, 1);
    EXPECT_EQ(c.lineage.founder, k / 2);
    EXPECT_EQ(c.lineage.birth_time, 1.0);
    EXPECT_EQ(c.lineage.birth_volume, event.divisions[k / 2].daughter_volumes[k % 2]);
    EXPECT_EQ(sim.lineage().at(c.id).parent, k / 2);
    const double v_b = c.lineage.birth_volume;
    EXPECT_NEAR(born.cells[k].volume / v_b, 1.0, 1e-6);
    EXPECT_NEAR(last.cells[k].volume / v_b, 1.25, 1e-5);  // a quarter cycle later
  }
}

// A run is a function of its seed: the same seed gives the same planes and the same
// trajectory, another seed other planes.
TEST(DivisionRun, TheSeedDecidesThePlanesAndReproducesTheRun) {
  auto planes_and_state = [](const std::string& name, int seed) {
    Scenario s = dividing_cells(name, 2, 1.25, ", seed: " + std::to_string(seed));
    Simulation sim(s);
    const auto outcome = sim.run();
    EXPECT_EQ(outcome.status, Simulation::Outcome::reached_end) << outcome.message;
    std::vector<double> normals;
    for (const auto& d : sim.divisions().at(0).divisions) normals.insert(normals.end(), d.normal.data(), d.normal.data() + 3);
    return std::make_pair(normals, read_trajectory_frame(s.output, -1).cells.at(3).positions);
  };
  const auto a = planes_and_state("seed_a", 5), b = planes_and_state("seed_b", 5), c = planes_and_state("seed_c", 6);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  ASSERT_EQ(a.first.size(), c.first.size());
  for (std::size_t k = 0; k < a.first.size(); k += 3)
    EXPECT_LT(std::abs(a.first[k] * c.first[k] + a.first[k + 1] * c.first[k + 1] + a.first[k + 2] * c.first[k + 2]),
              0.9999);
  const Scenario fixed = dividing_cells("seed_fixed_plane", 1, 1.0, ", division_plane: [0, 0, 2]");
  Simulation sim(fixed);
  const auto outcome = sim.run();
  ASSERT_EQ(outcome.status, Simulation::Outcome::reached_end) << outcome.message;
  EXPECT_EQ(sim.divisions().at(0).divisions.at(0).normal, Eigen::Vector3d(0, 0, 1));
}

// A restart from a frame after a division rebuilds the daughters from the file (ids,
// lineage, meshes, target volumes) and continues as the uninterrupted run does.
TEST(DivisionRun, RestartAfterADivisionEqualsTheUninterruptedRun) {
  const Scenario full = dividing_cells("restart_full", 1, 1.75, "");
  const auto full_outcome = Simulation(full).run();
  ASSERT_EQ(full_outcome.status, Simulation::Outcome::reached_end) << full_outcome.message;
  Scenario rest = dividing_cells("restart_rest", 1, 1.75, "");
  Simulation restarted(rest);
  restarted.restart_from(full.output, 5);  // t = 1.25, two daughters
  const auto outcome = restarted.run();
  ASSERT_EQ(outcome.status, Simulation::Outcome::reached_end) << outcome.message;
  const TrajectoryFrame a = read_trajectory_frame(full.output, -1), b = read_trajectory_frame(rest.output, -1);
  EXPECT_EQ(b.time, 1.75);
  ASSERT_EQ(b.cells.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(b.cells[k].id, a.cells[k].id);
    EXPECT_EQ(b.cells[k].lineage.birth_volume, a.cells[k].lineage.birth_volume);
    EXPECT_NEAR(b.cells[k].volume / a.cells[k].volume, 1.0, 1e-6);
    double worst = 0;
    for (std::size_t i = 0; i < a.cells[k].positions.size(); ++i)
      worst = std::max(worst, std::abs(a.cells[k].positions[i] - b.cells[k].positions[i]));
    EXPECT_LT(worst, 1e-4) << "cell " << a.cells[k].id;
  }
}

// A tension pattern is a material field: the daughters take it from where they were in the
// mother. gamma = 1 + 0.5 cos(theta) on a sphere cut at z = 0: the upper daughter's dome
// has mean tension 1.25, the lower one's 0.75 (the cut faces take the material of the
// mother's nearest limit point, on the same side), mirror images of each other; a daughter
// reading the pattern on her own new mesh would have a mean of ~1.
TEST(DivisionRun, DaughtersInheritTheMothersTensionPattern) {
  const std::string path = ::testing::TempDir() + "patterned_divide.yaml";
  {
    std::ofstream out(path);
    out << "time: {end: 0.1, output_interval: 0.1}\n"
        << "integrator: {method: ida, relative_tolerance: 1.0e-6, absolute_tolerance: 1.0e-8}\n"
        << "adhesion: {depth: 3.3333333333333335, width: 0.1, r_min: 0.3, skin: 0.1}\n"
        << "growth: {cycle_time: 0.1, division_plane: [0, 0, 1]}\n"
        << "cells:\n  - {radius: 1.0, level: 2, tension: 1.0, viscosity: 1.0, friction: 1.0,\n"
        << "     tension_pattern: [{A: 0, a: 0, value: 3.5449077018}, {A: 1, a: 0, value: 1.0233267079}]}\n";
  }
  Scenario s = read_scenario(path);
  s.output = ::testing::TempDir() + "patterned_divide.h5";
  Simulation sim(s);
  const auto outcome = sim.run();
  ASSERT_EQ(outcome.status, Simulation::Outcome::reached_end) << outcome.message;
  const TrajectoryFrame born = read_trajectory_frame(s.output, -1);
  ASSERT_EQ(born.cells.size(), 2u);
  const double upper = born.cells[0].energy / born.cells[0].area, lower = born.cells[1].energy / born.cells[1].area;
  std::printf("mean tension: upper daughter %.4f, lower %.4f\n", upper, lower);
  EXPECT_GT(upper, 1.15);
  EXPECT_LT(lower, 0.85);
  EXPECT_NEAR(upper + lower, 2.0, 0.02);  // gamma - 1 is odd in z
}
