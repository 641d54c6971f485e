// Verification (paper Sec. 3.1): instantaneous flow on a sphere driven by a tension pattern,
// against the analytic solution of Eqs. 33-35, for kappa~ = 0, 0.1, 1.
#include <gtest/gtest.h>

#include <numbers>

#include "assembly/cell_factory.hpp"
#include "assembly/flow_error.hpp"
#include "assembly/flow_solve.hpp"
#include "geometry/sphere_convergence.hpp"
#include "model/sphere_flow_solution.hpp"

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

struct Point {
  double h, error;
};

Point flow_error(int level, double kappa_tilde, SUNContext ctx) {
  const double l = 1, gamma_bar = 1, eta = 1;
  CellParameters p;
  p.tension_pattern = paper_pattern(gamma_bar, l);
  p.viscosity = eta;
  p.friction = 4 * eta / (l * l);
  p.kappa = kappa_tilde * gamma_bar * l * l;
  p.spontaneous_curvature = 1 / l;
  p.pressure.constrained = false;
  p.pressure.imposed = 2 * gamma_bar / l;
  const SphereCell cell = make_sphere_cell(level, l, Eigen::Vector3d::Zero(), p);
  const MechanicsSystem sys({cell.model});
  std::vector<double> y(cell.positions.data(), cell.positions.data() + cell.positions.size());
  const auto flow = solve_instantaneous_flow(sys, 0.0, y, ctx);
  const SphereFlowSolution exact({l, eta, p.friction, p.kappa, p.spontaneous_curvature, p.pressure.imposed, p.tension_pattern});
  const Eigen::Map<const Eigen::Matrix3Xd> V(flow.ydot.data(), 3, cell.model.num_vertices());
  double h = 0;
  for (const auto& e : cell.model.mesh->edges()) h += (cell.positions.col(e.v0) - cell.positions.col(e.v1)).norm();
  h /= static_cast<double>(cell.model.mesh->edges().size());
  return {h, relative_l2_velocity_error(*cell.model.table, cell.positions, V,
                                        [&](const Eigen::Vector3d& x) { return exact.velocity(x); })};
}

}  // namespace

class SphereFlow : public ::testing::TestWithParam<double> {};

TEST_P(SphereFlow, RelativeL2VelocityErrorConvergesQuadratically) {
  SundialsContext ctx;
  std::vector<double> h, err;
  for (int level = 2; level <= 4; ++level) {
    const Point pt = flow_error(level, GetParam(), ctx);
    h.push_back(pt.h);
    err.push_back(pt.error);
    std::printf("kappa~ %.1f level %d  h/l %.4f  relative L2 error %.3e\n", GetParam(), level, pt.h, pt.error);
  }
  const auto orders = observed_orders(h, err);
  for (double o : orders) std::printf("  observed order %.2f\n", o);
  EXPECT_GE(*std::min_element(orders.begin(), orders.end()), 1.8);
}

INSTANTIATE_TEST_SUITE_P(Kappa, SphereFlow, ::testing::Values(0.0, 0.1, 1.0));
