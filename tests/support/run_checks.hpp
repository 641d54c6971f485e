#pragma once
// A test run that ends other than as asked (a solver failure, intersecting surfaces, a failed
// write) makes its later comparisons meaningless: every run's outcome is asserted.
#include <gtest/gtest.h>

#include "simulation/simulation.hpp"

namespace activesurf::testing {

// Success when the run reached time.end or rest; otherwise the run's own message.
inline ::testing::AssertionResult ran_to_end(const Simulation::Outcome& outcome) {
  if (outcome.status == Simulation::Outcome::reached_end || outcome.status == Simulation::Outcome::equilibrium)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "the run ended early: " << outcome.message;
}

}  // namespace activesurf::testing
