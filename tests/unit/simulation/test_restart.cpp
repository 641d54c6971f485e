// Restart: 0 -> T equals 0 -> T/2 followed by a restart from the last frame to T.
#include <gtest/gtest.h>

#include <fstream>

#include "io/trajectory_file.hpp"
#include "simulation/simulation.hpp"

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
  Simulation(full).run();
  Scenario half = read_scenario(scenario_file(0.5, m));
  half.output = dir + "half_" + m + ".h5";
  Simulation(half).run();
  Scenario rest = read_scenario(scenario_file(1.0, m));
  rest.output = dir + "rest_" + m + ".h5";
  Simulation continued(rest);
  continued.restart_from(half.output, -1);
  continued.run();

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
