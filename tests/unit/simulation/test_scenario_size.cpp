// The size the driver announces before building (and its memory estimate rests on) is the
// size of the system it then builds.
#include <gtest/gtest.h>

#include <fstream>

#include "simulation/scenario.hpp"

using namespace activesurf;

TEST(ScenarioSize, UnknownsPredictedBeforeBuildingEqualTheBuiltSystem) {
  const std::string path = ::testing::TempDir() + "scenario_size.yaml";
  std::ofstream(path) << "time: {end: 1, output_interval: 0.5}\nintegrator: {method: ida}\n"
                      << "cells:\n"
                      << "  - {radius: 1, level: 1, tension: 1, viscosity: 1, friction: 0.3}\n"
                      << "  - {center: [3, 0, 0], radius: 1, level: 2, tension: 1, viscosity: 1, friction: 0.3,"
                      << " pressure: 2.0}\n"
                      << "  - {center: [6, 0, 0], radius: 1, level: 3, tension: 1, viscosity: 1, friction: 0.3}\n";
  const Scenario s = read_scenario(path);
  EXPECT_EQ(scenario_unknowns(s), build_system(s).system->size());
  EXPECT_EQ(scenario_unknowns(s), 3 * (42 + 162 + 642) + 2);  // two volume-constrained cells
}
