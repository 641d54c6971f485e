#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/sphere_fit.hpp"
#include "geometry/surface_integrals.hpp"
#include "mesh/icosphere.hpp"
#include "model/spherical_harmonics.hpp"

using namespace activesurf;

TEST(SphericalHarmonics, AreOrthonormalOnTheSphere) {
  // Quadrature over a fine fitted sphere; all harmonics up to degree 4.
  const ControlMesh ico = make_icosphere(4);
  const Eigen::Matrix3Xd X = fit_sphere(ico.mesh, ico.positions, 1.0);
  const BasisTable table(ico.mesh, triangle_rule(12));
  std::vector<std::pair<int, int>> modes;
  for (int A = 0; A <= 4; ++A)
    for (int a = -A; a <= A; ++a) modes.emplace_back(A, a);
  const int n = static_cast<int>(modes.size());
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(n, n);
  double area = 0;
  for_each_surface_point(table, X, [&](int, int, const SurfacePoint& p, double dS) {
    area += dS;
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i) y[i] = real_spherical_harmonic(modes[i].first, modes[i].second, p.x).value;
    gram += y * y.transpose() * dS;
  });
  gram *= 4 * std::numbers::pi / area;  // remove the small area error of the discrete sphere
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(SphericalHarmonics, KnownValuesWithoutCondonShortleyPhase) {
  const Eigen::Vector3d x(1, 0, 0), z(0, 0, 1);
  const double pi = std::numbers::pi;
  EXPECT_NEAR(real_spherical_harmonic(0, 0, x).value, 0.5 / std::sqrt(pi), 1e-15);
  EXPECT_NEAR(real_spherical_harmonic(1, 0, z).value, std::sqrt(3 / (4 * pi)), 1e-15);
  EXPECT_NEAR(real_spherical_harmonic(1, 1, x).value, std::sqrt(3 / (4 * pi)), 1e-15);  // +, no CS phase
  EXPECT_NEAR(real_spherical_harmonic(1, -1, Eigen::Vector3d(0, 1, 0)).value, std::sqrt(3 / (4 * pi)), 1e-15);
}

TEST(SphericalHarmonics, SurfaceGradientMatchesDirectionalDerivatives) {
  const Eigen::Vector3d d = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const Eigen::Vector3d t1 = d.cross(Eigen::Vector3d(0, 0, 1)).normalized(), t2 = d.cross(t1);
  const double h = 1e-6;
  for (int A = 1; A <= 4; ++A)
    for (int a = -A; a <= A; ++a) {
      const auto y = real_spherical_harmonic(A, a, d);
      EXPECT_NEAR(y.surface_gradient.dot(d), 0.0, 1e-13);
      for (const Eigen::Vector3d& t : {t1, t2}) {
        const double fd = (real_spherical_harmonic(A, a, d + h * t).value - real_spherical_harmonic(A, a, d - h * t).value) / (2 * h);
        EXPECT_NEAR(y.surface_gradient.dot(t), fd, 1e-7) << A << " " << a;
      }
    }
}
