// Restart: 0 -> T equals 0 -> T/2 followed by a restart from the last frame to T.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "io/trajectory_file.hpp"
#include "simulation/simulation.hpp"
#include "support/run_checks.hpp"

using namespace activesurf;

namespace {
std::string scenario_file(double t_end, const std::string& method) {
  const std::string path = ::testing::TempDir() + "restart_" + method + "_" + std::to_string(t_end) + ".yaml";
  std::ofstream(path) << "time: {end: " << t_end << ", output_interval: 0.25}\n"
                      << "integrator: {method: " << method << ", relative_tolerance: 1.0e-9, absolute_tolerance: 1.0e-11, dt: 0.01}\n"
                      << "cells:\n  - {semi_axes: [1.3, 0.877, 0.877], level: 1, tension: 1.0, bending_modulus: 0.02,"
                      << " viscosity: 1.0, friction: 0.3}\n";
  return path;
}

std::vector<double> final_positions(const std::string& path) { return read_trajectory_frame(path, -1).cells[0].positions; }
}  // namespace

class Restart : public ::testing::TestWithParam<std::string> {};

TEST_P(Restart, ContinuingFromAFrameMatchesTheUninterruptedRun) {
  const std::string dir = ::testing::TempDir(), m = GetParam();
  Scenario full = read_scenario(scenario_file(1.0, m));
  full.output = dir + "full_" + m + ".h5";
  ASSERT_TRUE(activesurf::testing::ran_to_end(Simulation(full).run()));
  Scenario half = read_scenario(scenario_file(0.5, m));
  half.output = dir + "half_" + m + ".h5";
  ASSERT_TRUE(activesurf::testing::ran_to_end(Simulation(half).run()));
  Scenario rest = read_scenario(scenario_file(1.0, m));
  rest.output = dir + "rest_" + m + ".h5";
  Simulation continued(rest);
  continued.restart_from(half.output, -1);
  ASSERT_TRUE(activesurf::testing::ran_to_end(continued.run()));

  EXPECT_EQ(read_trajectory_frame(rest.output, 0).time, 0.5);
  EXPECT_EQ(read_trajectory_frame(rest.output, -1).time, 1.0);
  const auto a = final_positions(full.output), b = final_positions(rest.output);
  double diff = 0, moved = 0;
  const auto start = read_trajectory_frame(full.output, 0).cells[0].positions;
  for (std::size_t i = 0; i < a.size(); ++i) diff = std::max(diff, std::abs(a[i] - b[i])), moved = std::max(moved, std::abs(a[i] - start[i]));
  std::printf("%s: max |full - restarted| = %.2e (the shape moved by %.2e)\n", m.c_str(), diff, moved);
  EXPECT_GT(moved, 1e-2);
  EXPECT_LT(diff, m == "ida" ? 1e-6 : 1e-12);  // Euler is deterministic step for step
}

INSTANTIATE_TEST_SUITE_P(Methods, Restart, ::testing::Values("ida", "euler"));

TEST(ReparametrisationEvent, PeriodicReparametrisationKeepsVolumeAndRestartsTheIntegrator) {
  const std::string path = ::testing::TempDir() + "reparam_event.yaml";
  std::ofstream(path) << "time: {end: 1.0, output_interval: 0.25}\n"
                      << "integrator: {method: ida, relative_tolerance: 1.0e-7, absolute_tolerance: 1.0e-9}\n"
                      << "reparametrisation: {period: 0.5, max_iterations: 20}\n"
                      << "cells:\n  - {semi_axes: [1.3, 0.877, 0.877], level: 1, tension: 1.0, viscosity: 1.0, friction: 0.3,\n"
                      << "     tension_pattern: [{A: 0, a: 0, value: 3.5449077018110318}, {A: 1, a: 0, value: 1.0}]}\n";
  Scenario s = read_scenario(path);
  s.output = ::testing::TempDir() + "reparam_event.h5";
  Simulation sim(s);
  ASSERT_TRUE(activesurf::testing::ran_to_end(sim.run()));
  ASSERT_EQ(sim.reparametrisations().size(), 2u);
  EXPECT_DOUBLE_EQ(sim.reparametrisations()[0].time, 0.5);
  EXPECT_DOUBLE_EQ(sim.reparametrisations()[1].time, 1.0);
  for (const auto& e : sim.reparametrisations()) {
    std::printf("%s\n", e.describe().c_str());
    ASSERT_EQ(e.cells.size(), 1u);
    EXPECT_TRUE(e.cells[0].accepted);
    EXPECT_LT(e.cells[0].max_I_after, e.cells[0].max_I_before);
  }
  const auto first = read_trajectory_frame(s.output, 0), last = read_trajectory_frame(s.output, -1);
  // The last frame holds the state after the event at t = 1 (what a restart continues from):
  // the volume the constraint kept, changed by that reparametrisation's own (reported) change.
  EXPECT_NEAR(last.cells[0].volume / first.cells[0].volume, 1.0 + sim.reparametrisations()[1].cells[0].volume_change, 1e-5);
  EXPECT_EQ(last.time, 1.0);
}

TEST(ReparametrisationEvent, MeshQualityThresholdIsLocatedByRootFinding) {
  // A pattern-driven flow distorts the mesh; the event must fire between output times, at
  // the time the worst I_e reaches the threshold.
  const std::string path = ::testing::TempDir() + "reparam_root.yaml";
  std::ofstream(path) << "time: {end: 3.0, output_interval: 1.0}\n"
                      << "integrator: {method: ida, relative_tolerance: 1.0e-6, absolute_tolerance: 1.0e-8}\n"
                      << "reparametrisation: {quality_threshold: 6.3, max_iterations: 20}\n"
                      << "cells:\n  - {radius: 1.0, level: 1, tension: 1.0, viscosity: 1.0, friction: 0.5,\n"
                      << "     tension_pattern: [{A: 0, a: 0, value: 3.5449077018110318}, {A: 1, a: 0, value: 1.5}]}\n";
  Scenario s = read_scenario(path);
  s.output = ::testing::TempDir() + "reparam_root.h5";
  Simulation sim(s);
  ASSERT_TRUE(activesurf::testing::ran_to_end(sim.run()));
  ASSERT_FALSE(sim.reparametrisations().empty());
  const ReparametrisationRecord& first = sim.reparametrisations().front();
  std::printf("%s\n", first.describe().c_str());
  EXPECT_GT(first.time, 0.0);
  EXPECT_GT(std::abs(std::remainder(first.time, 1.0)), 1e-3);  // not at an output time
  EXPECT_NEAR(first.cells.at(0).max_I_before, 6.3, 1e-4);     // located where I_e = threshold
}

// What ParaView shows through the sidecar is the limit surface of the frame's control points
// (the intersection guard's tessellation) and its velocities, not the control polyhedron.
TEST(TrajectoryOutput, SurfaceDatasetsAreTheLimitTessellationOfEachFrame) {
  Scenario s = read_scenario(scenario_file(0.5, "ida"));
  s.output = ::testing::TempDir() + "surface_output.h5";
  Simulation sim(s);
  ASSERT_TRUE(activesurf::testing::ran_to_end(sim.run()));
  const MechanicsSystem& sys = sim.system();
  const LimitTessellator tessellator(*sys.cell(0).mesh);
  for (int k : {0, -1}) {
    const CellFrame f = read_trajectory_frame(s.output, k).cells.at(0);
    const int n = sys.cell(0).num_vertices();
    const Tessellation at = tessellator.tessellate(Eigen::Map<const Eigen::Matrix3Xd>(f.positions.data(), 3, n));
    const Tessellation rate = tessellator.tessellate(Eigen::Map<const Eigen::Matrix3Xd>(f.velocities.data(), 3, n));
    ASSERT_EQ(f.surface_positions.size(), 3 * at.vertices.size());
    ASSERT_EQ(f.surface_velocities.size(), 3 * rate.vertices.size());
    double worst = 0;
    for (std::size_t p = 0; p < at.vertices.size(); ++p)
      for (int d = 0; d < 3; ++d)
        worst = std::max({worst, std::abs(f.surface_positions[3 * p + d] - at.vertices[p][d]),
                          std::abs(f.surface_velocities[3 * p + d] - rate.vertices[p][d])});
    EXPECT_LT(worst, 1e-14);
  }
}
