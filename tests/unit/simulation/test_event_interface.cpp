// The run loop's event interface (lib/events: Event), with events of the test's own on a
// spheroid relaxing to a sphere: an event that watches a root function and changes nothing
// leaves the trajectory bit-identical (the integrator is not restarted); an event that turns
// the cells at a stop time of its own has the run continue from the turned state.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "io/trajectory_file.hpp"
#include "simulation/simulation.hpp"

using namespace activesurf;

namespace {

Scenario spheroid(const std::string& name) {
  const std::string path = ::testing::TempDir() + name + ".yaml";
  std::ofstream(path) << "time: {end: 0.5, output_interval: 0.1}\n"
                      << "integrator: {method: ida, relative_tolerance: 1.0e-7, absolute_tolerance: 1.0e-9}\n"
                      << "cells:\n  - {semi_axes: [1.6, 0.8, 0.8], level: 2, tension: 1.0, bending_modulus: 0.02,"
                      << " viscosity: 1.0, friction: 0.3}\n";
  Scenario s = read_scenario(path);
  s.output = ::testing::TempDir() + name + ".h5";
  return s;
}

// The largest x of any control point: the spheroid's tip retracts through `level` as it relaxes.
double tip(const MechanicsSystem& system, const double* y) {
  double x = -1e300;
  for (int c = 0; c < system.num_cells(); ++c)
    for (int a = 0; a < system.cell(c).num_vertices(); ++a) x = std::max(x, y[system.first_dof(c) + 3 * a]);
  return x;
}

// Stops the integrator where the tip passes `level`, and changes nothing.
class TipWatcher : public Event {
 public:
  explicit TipWatcher(double level) : level_(level) {}
  std::vector<RootFunction> root_functions(const CellPopulation& cells) override {
    const MechanicsSystem* system = cells.system.get();
    // An event function is bound - the largest measure over the cells: with the measure -tip,
    // that is the smallest tip - level (here one cell's).
    return {{-level_, cell_measure(system, [](const TriangleMesh&, const auto& X) { return -X.row(0).maxCoeff(); })}};
  }
  std::optional<EventOutcome> apply(double t, CellPopulation& cells) override {
    stops.push_back({t, tip(*cells.system, cells.y.data())});
    return std::nullopt;
  }
  std::vector<std::pair<double, double>> stops;  // (time, tip) at every stop offered

 private:
  double level_;
};

// Turns every cell by a quarter turn about z, (x, y, z) -> (-y, x, z), at time `when` (once):
// exact in floating point, and the discrete model is invariant under it (its quadrature lives
// in the parameter domain), unlike a translation, which moves the volume's quadrature error.
class QuarterTurn : public Event {
 public:
  explicit QuarterTurn(double when) : when_(when) {}
  double next_stop(const CellPopulation&) const override {
    return done_ ? std::numeric_limits<double>::infinity() : when_;
  }
  std::optional<EventOutcome> apply(double t, CellPopulation& cells) override {
    if (done_ || t < when_ * (1 - 1e-12)) return std::nullopt;
    done_ = true;
    const MechanicsSystem& s = *cells.system;
    for (int c = 0; c < s.num_cells(); ++c)
      for (int a = 0; a < s.cell(c).num_vertices(); ++a) {
        double* p = cells.y.data() + s.first_dof(c) + 3 * a;
        const double x = p[0];
        p[0] = -p[1];
        p[1] = x;
      }
    return EventOutcome{"turned at t = " + std::to_string(t), ""};
  }

 private:
  double when_;
  bool done_ = false;
};

std::vector<double> positions(const std::string& h5, int frame) { return read_trajectory_frame(h5, frame).cells[0].positions; }

}  // namespace

TEST(EventInterface, AnEventThatChangesNothingLeavesTheTrajectoryBitIdentical) {
  const Scenario plain = spheroid("events_plain"), watched = spheroid("events_watched");
  Simulation without(plain);
  ASSERT_EQ(without.run().status, Simulation::Outcome::reached_end);
  // The tip's level half way between its positions at the first two frames: crossed once.
  const double x0 = tip(without.system(), read_trajectory_frame(plain.output, 0).cells[0].positions.data());
  const double x1 = tip(without.system(), read_trajectory_frame(plain.output, 1).cells[0].positions.data());
  ASSERT_GT(x0, x1);
  Simulation with(watched);
  auto watcher = std::make_unique<TipWatcher>(0.5 * (x0 + x1));
  TipWatcher* seen = watcher.get();
  with.add_event(std::move(watcher));
  ASSERT_EQ(with.run().status, Simulation::Outcome::reached_end);
  // The root was located (a stop between the first two outputs, the tip at the level) ...
  int roots = 0;
  for (const auto& [t, x] : seen->stops)
    if (t > 1e-9 && t < 0.1 - 1e-9) {
      ++roots;
      EXPECT_NEAR(x, 0.5 * (x0 + x1), 1e-6);
    }
  EXPECT_EQ(roots, 1);
  EXPECT_TRUE(with.event_log().empty());
  // ... and the run went on as if it had not stopped: every frame equal to the last bit.
  for (int f = 0; f < 6; ++f) EXPECT_EQ(positions(watched.output, f), positions(plain.output, f)) << "frame " << f;
}

TEST(EventInterface, AnEventThatTurnsTheCellsHasTheRunContinueFromTheTurnedState) {
  const Scenario plain = spheroid("events_unturned"), turned = spheroid("events_turned");
  Simulation without(plain);
  ASSERT_EQ(without.run().status, Simulation::Outcome::reached_end);
  Simulation with(turned);
  with.add_event(std::make_unique<QuarterTurn>(0.25));
  ASSERT_EQ(with.run().status, Simulation::Outcome::reached_end);
  ASSERT_EQ(with.event_log().size(), 1u);
  EXPECT_DOUBLE_EQ(with.event_log()[0].time, 0.25);  // its own stop time, between two outputs
  // Before the turn the frames agree; from t = 0.25
  // on the run is the unturned one turned, to the integrator's tolerance (the restart changes
  // its steps), while the spheroid's long axis, x, becomes y.
  for (int f = 0; f < 6; ++f) {
    const std::vector<double> a = positions(turned.output, f), b = positions(plain.output, f);
    ASSERT_EQ(a.size(), b.size());
    double worst = 0, unturned = 0;
    for (std::size_t i = 0; i < a.size(); i += 3) {
      const double bx = f >= 3 ? -b[i + 1] : b[i], by = f >= 3 ? b[i] : b[i + 1];
      worst = std::max({worst, std::abs(a[i] - bx), std::abs(a[i + 1] - by), std::abs(a[i + 2] - b[i + 2])});
      unturned = std::max(unturned, std::abs(a[i] - b[i]));
    }
    EXPECT_LT(worst, 2e-6) << "frame " << f;  // measured 5e-7
    if (f >= 3) {
      EXPECT_GT(unturned, 0.5) << "frame " << f;
    }
  }
}
