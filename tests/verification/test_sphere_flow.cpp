// Verification (paper Sec. 3.1): instantaneous flow on a sphere driven by a tension pattern,
// against the analytic solution of Eqs. 33-35, for kappa~ = 0, 0.1, 1 (xi l^2 / eta = 4,
// C0 l = 1, P = 2 gamma_bar / l). docs/sphere-flow.md records the measured tables.
#include <gtest/gtest.h>

#include <numbers>

#include "studies/sphere_flow_study.hpp"
#include "studies/sphere_convergence.hpp"

using namespace activesurf;

namespace {

// gamma^00 = 2 sqrt(pi) gamma_bar l, gamma^Aa = gamma_bar l a^2 / A^2 for 2 <= A <= 4.
std::vector<HarmonicCoefficient> paper_pattern(double gamma_bar, double l) {
  std::vector<HarmonicCoefficient> c = {{0, 0, 2 * std::sqrt(std::numbers::pi) * gamma_bar * l}};
  for (int A = 2; A <= 4; ++A)
    for (int a = -A; a <= A; ++a)
      if (a != 0) c.push_back({A, a, gamma_bar * l * a * a / (A * A)});
  return c;
}

SphereFlowSetup paper_setup(double kappa_tilde, SphereFit fit = SphereFit::limit_points) {
  const double l = 1.0, gamma_bar = 1.0, eta = 1.0;
  SphereFlowSetup s;
  s.physics = {l, eta, 4 * eta / (l * l), kappa_tilde * gamma_bar * l * l, 1 / l, 2 * gamma_bar / l,
               paper_pattern(gamma_bar, l)};
  s.sphere_fit = fit;
  return s;
}

}  // namespace

struct Study {
  std::vector<double> h, gradient, full, low;
};

Study refine(double kappa_tilde, SphereFit fit = SphereFit::limit_points) {
  SundialsContext ctx;
  Study s;
  for (int level = 2; level <= 4; ++level) {
    const SphereFlowLevel r = run_sphere_flow_level(level, paper_setup(kappa_tilde, fit), ctx);
    s.h.push_back(r.h), s.gradient.push_back(r.gradient_error), s.full.push_back(r.error);
    s.low.push_back(r.low_mode_error);
    std::printf("kappa~ %.1f level %d  h/l %.4f  gradient-driven %.3e  full %.3e  full, degrees <= 8 %.3e\n",
                kappa_tilde, level, r.h, r.gradient_error, r.error, r.low_mode_error);
  }
  return s;
}

double slowest_order(const std::vector<double>& h, const std::vector<double>& error) {
  const auto orders = observed_orders(h, error);
  for (double o : orders) std::printf("  observed order %.2f\n", o);
  return *std::min_element(orders.begin(), orders.end());
}

// The flow the tension gradient drives (the numerical flow minus that of the same discrete
// sphere under the uniform tension alone) converges at second order; bending enters only
// the uniform balance on a sphere (Eq. 35), so it is the same for every kappa.
TEST(SphereFlowGradientDriven, ConvergesQuadraticallyAndDoesNotDependOnBending) {
  const Study s = refine(0.0);
  EXPECT_GE(slowest_order(s.h, s.gradient), 1.8);
  EXPECT_LT(s.gradient.back(), 5e-4);  // the bound at level 4 (2562 vertices, h/l = 0.075)
  SundialsContext ctx;
  const double stiff = run_sphere_flow_level(3, paper_setup(1.0), ctx).gradient_error;
  EXPECT_NEAR(stiff / s.gradient[1], 1.0, 1e-6);
}

// Without bending the whole error converges, limited to ~first order in L2 by the curvature
// defect of the 12 valence-5 neighbourhoods; its low modes converge faster.
TEST(SphereFlowGradientDriven, WithoutBendingTheFullErrorConverges) {
  const Study s = refine(0.0);
  EXPECT_LT(s.full.back(), s.full[1]);
  EXPECT_LT(s.full.back(), 1e-3);
  EXPECT_GE(slowest_order(s.h, s.low), 1.8);
}

// With bending the full L2 error grows at the mesh scale (docs/sphere-flow.md), but every
// mode of degree <= 8 of it converges at second order, with a bound that grows with kappa.
class SphereFlow : public ::testing::TestWithParam<double> {};

TEST_P(SphereFlow, LowModesOfTheFullErrorConvergeQuadraticallyWithBending) {
  const double kappa_tilde = GetParam();
  const Study s = refine(kappa_tilde);
  EXPECT_GE(slowest_order(s.h, s.low), 1.8);
  EXPECT_LT(s.low.back(), 2.5e-3 * kappa_tilde);  // measured 2.3e-4 (0.1), 1.7e-3 (1)
  EXPECT_GT(s.low.back(), 1e-4 * kappa_tilde);    // and it is the bending that drives it
}

INSTANTIATE_TEST_SUITE_P(Kappa, SphereFlow, ::testing::Values(0.1, 1.0));

// The remedy (docs/sphere-flow.md): the initial sphere fitted to the discrete equilibrium of
// the cell's own uniform tension and bending. The spurious flow of the valence-5 vertices is
// gone and the full error converges for every kappa (measured for kappa~ = 1: 5.6e-3,
// 3.8e-4, 8.8e-5 against 0.11, 0.32, 0.70 on the interpolated sphere).
class SphereFlowOnTheEquilibriumSphere : public ::testing::TestWithParam<double> {};

TEST_P(SphereFlowOnTheEquilibriumSphere, FullErrorConvergesWithBending) {
  const double kappa_tilde = GetParam();
  const Study s = refine(kappa_tilde, SphereFit::equilibrium);
  EXPECT_GE(slowest_order(s.h, s.full), 1.8);
  EXPECT_LT(s.full.back(), 2e-4);
}

INSTANTIATE_TEST_SUITE_P(Kappa, SphereFlowOnTheEquilibriumSphere, ::testing::Values(0.1, 1.0));
