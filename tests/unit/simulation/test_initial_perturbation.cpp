// The seeded perturbation of the initial cells (simulation/initial_perturbation.hpp): seeded,
// nothing at amplitude 0, rotations uniform and harmless to a sphere, noise radial, bounded,
// of the stated size, volume kept; bad settings named.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "geometry/limit_positions.hpp"
#include "geometry/surface_integrals.hpp"
#include "simulation/scenario.hpp"

using namespace activesurf;

namespace {

std::string scenario_file(const std::string& extra) {
  // Named by the test too: ctest runs each test in its own process, several at once, and a
  // counter alone gave two of them the same file.
  static int n = 0;
  const std::string path = ::testing::TempDir() + "perturbation_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" + std::to_string(n++) + ".yaml";
  std::ofstream(path) << "time: {end: 1, output_interval: 0.5}\nintegrator: {method: ida}\n" << extra
                      << "cells:\n"
                      << "  - {radius: 1, level: 2, tension: 1, viscosity: 1, friction: 0.3}\n"
                      << "  - {center: [3, 0, 0], semi_axes: [1.2, 1.0, 0.9], level: 2, tension: 1, viscosity: 1,"
                      << " friction: 0.3}\n";
  return path;
}

BuiltSystem built(const std::string& extra) { return build_system(read_scenario(scenario_file(extra))); }

// Control points of cell c (3 x N) of a built system's initial state.
Eigen::Matrix3Xd points(const BuiltSystem& b, int c) {
  const int n = b.system->cell(c).mesh->num_vertices();
  const std::size_t offset = c == 0 ? 0 : std::size_t(3 * b.system->cell(0).mesh->num_vertices() + 1);
  return Eigen::Map<const Eigen::Matrix3Xd>(b.y0.data() + offset, 3, n);
}

// Measured about the cell's centre: the quadrature of a translated closed surface's volume
// has an error of its own (c . int n dS), which a linear map does not add.
double volume(const BuiltSystem& b, int c, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  return measure_surface(*b.system->cell(c).table, points(b, c).colwise() - centre).volume;
}

}  // namespace

TEST(InitialPerturbation, AmplitudeZeroWithoutRotationChangesNothing) {
  EXPECT_EQ(built("perturbation: {amplitude: 0, seed: 5}\n").y0, built("").y0);
}

TEST(InitialPerturbation, SameSeedSameStateAnotherSeedAnother) {
  const std::string a = "perturbation: {amplitude: 0.01, rotate: true, seed: 3}\n";
  EXPECT_EQ(built(a).y0, built(a).y0);
  const auto other = built("perturbation: {amplitude: 0.01, rotate: true, seed: 4}\n").y0;
  EXPECT_GT((Eigen::Map<const Eigen::VectorXd>(other.data(), other.size()) -
             Eigen::Map<const Eigen::VectorXd>(built(a).y0.data(), other.size())).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(InitialPerturbation, RotationsAreUniformOnSO3) {
  // Orthogonal with det 1; the image of a fixed axis uniform on the sphere: mean 0 and
  // second moments 1/3 (2000 draws: standard errors ~0.013 and ~0.007).
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), second = Eigen::Vector3d::Zero();
  const int draws = 2000;
  for (int k = 0; k < draws; ++k) {
    const Eigen::Matrix3d r = initial_rotation(7, k);
    ASSERT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    ASSERT_NEAR(r.determinant(), 1.0, 1e-14);
    const Eigen::Vector3d z = r.col(2);
    mean += z / draws;
    second += z.cwiseProduct(z) / draws;
  }
  EXPECT_LT(mean.norm(), 0.06);
  EXPECT_LT((second - Eigen::Vector3d::Constant(1.0 / 3)).cwiseAbs().maxCoeff(), 0.03);
}

TEST(InitialPerturbation, ARotatedSphereIsTheSameSphereOnATurnedMesh) {
  const BuiltSystem plain = built(""), turned = built("perturbation: {rotate: true, seed: 2}\n");
  const Eigen::Matrix3Xd x0 = points(plain, 0), x = points(turned, 0);
  EXPECT_GT((x - x0).cwiseAbs().maxCoeff(), 0.1);  // the net did turn
  // Its limit surface is the unit sphere as well as the unturned one's (the fit's error).
  const auto radius_error = [](const Eigen::Matrix3Xd& limit) {
    return (limit.colwise().norm().array() - 1.0).abs().maxCoeff();
  };
  const double fit = radius_error(limit_positions(*plain.system->cell(0).mesh, x0));
  EXPECT_NEAR(radius_error(limit_positions(*turned.system->cell(0).mesh, x)), fit, 1e-12);
  EXPECT_NEAR(volume(turned, 0), volume(plain, 0), 1e-12);
  // The material points (where a tension pattern is sampled) turn with the net, so the pattern
  // stays where the scenario put it.
  EXPECT_LT((turned.material.at(0) - x).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(InitialPerturbation, NoiseIsRadialBoundedOfItsSizeAndKeepsTheVolume) {
  const double a = 0.01;
  const BuiltSystem plain = built(""), noisy = built("perturbation: {amplitude: 0.01, seed: 9}\n");
  for (int c : {0, 1}) {
    const Eigen::Matrix3Xd x0 = points(plain, c), x = points(noisy, c);
    const Eigen::Vector3d centre = c == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(3, 0, 0);
    // Radial on the unit sphere before the semi-axes: each point stays on its ray through the
    // centre for the sphere; for the ellipsoid the ray is mapped by the semi-axes, still a ray.
    const Eigen::ArrayXd ratio = (x.colwise() - centre).colwise().norm().array() /
                                 (x0.colwise() - centre).colwise().norm().array();
    for (Eigen::Index i = 0; i < x.cols(); ++i)
      ASSERT_LT(((x.col(i) - centre).normalized() - (x0.col(i) - centre).normalized()).norm(), 1e-12);
    const double scale = ratio.mean();  // the volume-keeping rescale, close to 1
    EXPECT_LT(std::abs(scale - 1), a / 10);
    // The draws, uniform in [-1, 1], shifted by their mean (~0.02: the scale is estimated).
    const Eigen::ArrayXd u = (ratio / scale - 1) / a;
    EXPECT_LE(u.abs().maxCoeff(), 1.05);
    EXPECT_GT(u.abs().maxCoeff(), 0.95);
    EXPECT_NEAR(std::sqrt(u.square().mean()), 1 / std::sqrt(3.0), 0.06);  // 642 draws
    EXPECT_NEAR(volume(noisy, c, centre) / volume(plain, c, centre), 1.0, 1e-12);
  }
  // Each cell its own draws.
  const Eigen::ArrayXd r0 = points(noisy, 0).colwise().norm().array() / points(plain, 0).colwise().norm().array();
  const Eigen::ArrayXd r1 = (points(noisy, 1).colwise() - Eigen::Vector3d(3, 0, 0)).colwise().norm().array() /
                            (points(plain, 1).colwise() - Eigen::Vector3d(3, 0, 0)).colwise().norm().array();
  EXPECT_GT((r0 - r1).abs().maxCoeff(), a / 2);
}

TEST(InitialPerturbation, BadSettingsAreNamed) {
  const std::pair<std::string, std::string> cases[] = {
      {"perturbation: {amplitude: 0.2}\n", "perturbation.amplitude: must be in [0, 0.1]"},
      {"perturbation: {amplitude: -0.01}\n", "perturbation.amplitude: must be in [0, 0.1]"},
      {"perturbation: {seed: -1}\n", "perturbation.seed: must be >= 0"},
      {"perturbation: {rotate: maybe}\n", "perturbation.rotate: expected"},
      {"perturbation: {amplitud: 0.01}\n", "perturbation.amplitud: unknown key (did you mean 'perturbation.amplitude'?)"},
  };
  for (const auto& [text, message] : cases) {
    try {
      read_scenario(scenario_file(text));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

TEST(InitialPerturbation, TheSeedIsStoredEvenWhenDefaulted) {
  const Scenario s = read_scenario(scenario_file("perturbation: {amplitude: 0.001}\n"));
  EXPECT_NE(s.resolved.find("seed: 1"), std::string::npos) << s.resolved;
}
