// Verification (paper Sec. 3.1): instantaneous flow on a sphere driven by a tension pattern,
// against the analytic solution of Eqs. 33-35, for kappa~ = 0, 0.1, 1 (xi l^2 / eta = 4,
// C0 l = 1, P = 2 gamma_bar / l). docs/sphere-flow.md records the measured tables.
#include <gtest/gtest.h>

#include <numbers>

#include "assembly/sphere_flow_study.hpp"
#include "geometry/sphere_convergence.hpp"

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

SphereFlowSetup paper_setup(double kappa_tilde) {
  const double l = 1.0, gamma_bar = 1.0, eta = 1.0;
  SphereFlowSetup s;
  s.physics = {l, eta, 4 * eta / (l * l), kappa_tilde * gamma_bar * l * l, 1 / l, 2 * gamma_bar / l,
               paper_pattern(gamma_bar, l)};
  return s;
}

}  // namespace

class SphereFlow : public ::testing::TestWithParam<double> {};

TEST_P(SphereFlow, TensionGradientDrivenFlowConvergesQuadratically) {
  SundialsContext ctx;
  std::vector<double> h, err, full;
  for (int level = 2; level <= 4; ++level) {
    const SphereFlowLevel r = run_sphere_flow_level(level, paper_setup(GetParam()), ctx);
    h.push_back(r.h), err.push_back(r.gradient_error), full.push_back(r.error);
    std::printf("kappa~ %.1f level %d  h/l %.4f  gradient-driven error %.3e  full error %.3e\n", GetParam(),
                level, r.h, r.gradient_error, r.error);
  }
  const auto orders = observed_orders(h, err);
  for (double o : orders) std::printf("  observed order %.2f\n", o);
  EXPECT_GE(*std::min_element(orders.begin(), orders.end()), 1.8);
  EXPECT_LT(err.back(), 5e-4);  // the bound at level 4 (2562 vertices, h/l = 0.075)
  if (GetParam() == 0.0) {
    // Without bending the full error converges too, limited to ~first order by the
    // curvature defect of the 12 valence-5 neighbourhoods.
    EXPECT_LT(full.back(), full[1]);
    EXPECT_LT(full.back(), 1e-3);
  }
}

INSTANTIATE_TEST_SUITE_P(Kappa, SphereFlow, ::testing::Values(0.0, 0.1, 1.0));
