// Growth (paper Sec. 3.4): each cell's target volume V0(t) = V0(0) (1 + t / t_D,I), with
// per-cell cycle times drawn from a counter-based generator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include "io/trajectory_file.hpp"
#include "events/counter_random.hpp"
#include "simulation/simulation.hpp"

using namespace activesurf;

namespace {
std::string growing_cells(const std::string& name, const std::string& method, const std::string& growth, int cells) {
  const std::string path = ::testing::TempDir() + name + ".yaml";
  std::ofstream out(path);
  out << "time: {end: 2.0, output_interval: 0.5}\n"
      << "integrator: {method: " << method << ", relative_tolerance: 1.0e-8, absolute_tolerance: 1.0e-10, dt: 0.01}\n"
      << "growth: " << growth << "\ncells:\n";
  for (int c = 0; c < cells; ++c)
    out << "  - {center: [" << 4 * c << ", 0, 0], semi_axes: [1.2, 0.9, 0.9], level: 1, tension: 1.0,"
        << " viscosity: 1.0, friction: 0.3, volume_relaxation_time: 0.05}\n";
  return path;
}
}  // namespace

class Growth : public ::testing::TestWithParam<std::string> {};

// The volume row holds V to V0(t) (IDA: its rate form with relaxation; Euler: V = V0 at every
// step), so an isolated cell's volume follows V0 to the solver tolerance while it relaxes.
TEST_P(Growth, AnIsolatedCellsVolumeFollowsItsTargetVolume) {
  Scenario s = read_scenario(growing_cells("growth_" + GetParam(), GetParam(), "{cycle_time: 4.0}", 1));
  s.output = ::testing::TempDir() + "growth_" + GetParam() + ".h5";
  const auto outcome = Simulation(s).run();
  ASSERT_EQ(outcome.status, Simulation::Outcome::reached_end) << outcome.message;
  const double v0 = read_trajectory_frame(s.output, 0).cells[0].volume;
  ASSERT_EQ(trajectory_frame_count(s.output), 5);
  for (int k = 1; k < 5; ++k) {
    const TrajectoryFrame f = read_trajectory_frame(s.output, k);
    const double expected = v0 * (1 + f.time / 4.0);
    std::printf("%s t = %.1f: V / V0(t) - 1 = %.2e\n", GetParam().c_str(), f.time, f.cells[0].volume / expected - 1);
    EXPECT_NEAR(f.cells[0].volume / expected, 1.0, 1e-6);
  }
  EXPECT_NEAR(read_trajectory_frame(s.output, -1).cells[0].volume / v0, 1.5, 1e-6);  // half a cycle
}

INSTANTIATE_TEST_SUITE_P(Methods, Growth, ::testing::Values("ida", "euler"));

TEST(Growth, CycleTimesSpreadPerCellReproduciblyFromTheSeed) {
  Scenario a = read_scenario(growing_cells("spread_a", "ida", "{cycle_time: 4.0, cycle_time_spread: 0.5, seed: 7}", 3));
  Scenario b = read_scenario(growing_cells("spread_b", "ida", "{cycle_time: 4.0, cycle_time_spread: 0.5, seed: 7}", 3));
  Scenario c = read_scenario(growing_cells("spread_c", "ida", "{cycle_time: 4.0, cycle_time_spread: 0.5, seed: 8}", 3));
  std::set<double> times;
  for (std::uint64_t k = 0; k < 3; ++k) {
    const double t = a.growth.cycle_time_of(k);
    EXPECT_GE(t, 2.0);
    EXPECT_LT(t, 6.0);
    EXPECT_EQ(t, b.growth.cycle_time_of(k));
    EXPECT_NE(t, c.growth.cycle_time_of(k));
    times.insert(t);
  }
  EXPECT_EQ(times.size(), 3u);
  // The built system grows each cell at V0(0) / t_D,I.
  const BuiltSystem built = build_system(a);
  for (int k = 0; k < 3; ++k) {
    const PressureControl& p = built.system->cell(k).pressure;
    EXPECT_NEAR(p.volume_rate * a.growth.cycle_time_of(k) / p.target_volume, 1.0, 1e-14);
  }
}

TEST(Growth, TheSeedIsStoredInTheResolvedConfigurationEvenWhenDefaulted) {
  const Scenario s = read_scenario(growing_cells("seed_default", "ida", "{cycle_time: 4.0}", 1));
  EXPECT_EQ(s.growth.seed, 1u);
  EXPECT_NE(s.resolved.find("seed: 1"), std::string::npos) << s.resolved;
}

// The generator behind cycle times (and, later, division planes): uniform on [0, 1)
// (Kolmogorov-Smirnov at 99 %), independent of the order of the draws.
TEST(CounterRandom, UniformAndAPureFunctionOfItsCounters) {
  const int n = 20000;
  std::vector<double> u;
  for (int k = 0; k < n; ++k) u.push_back(counter_uniform(42, static_cast<std::uint64_t>(k), RandomStream::cycle_time));
  std::vector<double> sorted = u;
  std::sort(sorted.begin(), sorted.end());
  double d = 0;
  for (int k = 0; k < n; ++k) d = std::max({d, std::abs(sorted[k] - double(k) / n), std::abs(sorted[k] - double(k + 1) / n)});
  EXPECT_LT(d, 1.63 / std::sqrt(double(n)));
  EXPECT_EQ(counter_uniform(42, 17, RandomStream::cycle_time), u[17]);  // drawn again, alone: the same
  EXPECT_NE(counter_uniform(42, 17, RandomStream::division_plane), u[17]);
}

// Division planes will be drawn with counter_unit_vector: uniform on the sphere. Every
// component is uniform in [-1, 1] for a uniform direction (Archimedes), so each of the
// three passes Kolmogorov-Smirnov at 99 %, and the second moments are I / 3.
TEST(CounterRandom, UnitVectorsAreUniformOnTheSphere) {
  const int n = 20000;
  std::array<std::vector<double>, 3> comp;
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (int k = 0; k < n; ++k) {
    const auto v = counter_unit_vector(9, 3, RandomStream::division_plane, static_cast<std::uint64_t>(k));
    const Eigen::Vector3d u(v[0], v[1], v[2]);
    EXPECT_NEAR(u.norm(), 1.0, 1e-14);
    second += u * u.transpose() / n;
    for (int d = 0; d < 3; ++d) comp[d].push_back(u[d]);
  }
  for (auto& c : comp) {
    std::sort(c.begin(), c.end());
    double ks = 0;
    for (int k = 0; k < n; ++k)
      ks = std::max({ks, std::abs((c[k] + 1) / 2 - double(k) / n), std::abs((c[k] + 1) / 2 - double(k + 1) / n)});
    EXPECT_LT(ks, 1.63 / std::sqrt(double(n)));
  }
  EXPECT_LT((second - Eigen::Matrix3d::Identity() / 3).cwiseAbs().maxCoeff(), 0.01);
}
