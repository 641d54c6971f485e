// A run that cannot start says why and leaves no file behind. Valid scenarios can no longer
// get there (every value has a documented range), so the state is made in code.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "simulation/simulation.hpp"

using namespace activesurf;

TEST(SimulationFailures, AStateIdaCannotStartFromIsOneLineAndNoFile) {
  const std::string path = ::testing::TempDir() + "no_start.yaml";
  std::ofstream(path) << "time: {end: 1.0, output_interval: 0.5}\nintegrator: {method: ida}\ncells:\n"
                      << "  - {semi_axes: [1.3, 0.877, 0.877], level: 1, tension: 1.0, viscosity: 1.0, friction: 0.3}\n";
  Scenario s = read_scenario(path);
  s.output = ::testing::TempDir() + "no_start.h5";
  std::filesystem::remove(s.output);
  s.cells[0].parameters.tension = 1e300;  // forces overflow: no consistent start exists
  Simulation sim(s);
  const auto outcome = sim.run();
  EXPECT_EQ(outcome.status, Simulation::Outcome::solver_failure);
  EXPECT_NE(outcome.message.find("cannot start the integration"), std::string::npos) << outcome.message;
  EXPECT_NE(outcome.message.find("nothing was written"), std::string::npos) << outcome.message;
  EXPECT_EQ(outcome.message.find('\n'), std::string::npos) << outcome.message;
  EXPECT_FALSE(std::filesystem::exists(s.output));
}
