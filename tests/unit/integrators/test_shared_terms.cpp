// The IDA residual and the Euler step are assembled from one list of terms: the step
// residual at X + dt V (incremental dissipation about X) tends to the IDA residual at
// (X, V) as dt -> 0, at first order. A term present in one and missing in the other leaves
// an O(1) difference (its force), which this would catch.
#include <gtest/gtest.h>

#include "support/test_systems.hpp"

using namespace activesurf;
using activesurf::testing::make_test_system;

TEST(SharedTerms, EulerStepResidualTendsToTheIdaResidualAsTheStepShrinks) {
  // Tension pattern, bending with spontaneous curvature, viscosity, friction, pressure and
  // adhesion between two cells all take part.
  const auto t = make_test_system({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2.25, 0, 0)}, 1, true);
  const MechanicsSystem& sys = *t.system;
  ASSERT_FALSE(sys.contacts().empty());
  const int n = sys.size();
  std::vector<double> F(n);
  sys.residual(0.0, t.y.data(), t.yp.data(), F.data());
  auto position_rows_norm = [&](const std::vector<double>& v) {
    double s = 0;
    for (int c = 0; c < sys.num_cells(); ++c)
      for (int i = 0; i < 3 * sys.cell(c).num_vertices(); ++i) s = std::max(s, std::abs(v[sys.first_dof(c) + i]));
    return s;
  };
  const double scale = position_rows_norm(F);
  std::vector<double> differences;
  for (double dt : {1e-2, 5e-3, 2.5e-3}) {
    std::vector<IncrementalDissipation> phi;
    for (int c = 0; c < sys.num_cells(); ++c) {
      const CellModel& m = sys.cell(c);
      phi.emplace_back(m.dissipation.viscosity(), m.dissipation.friction());
      phi.back().set_previous_state(*m.table, Eigen::Map<const Eigen::Matrix3Xd>(t.y.data() + sys.first_dof(c), 3, m.num_vertices()), dt);
    }
    std::vector<double> u(n), G(n);
    for (int i = 0; i < n; ++i) u[i] = t.y[i] + dt * t.yp[i];
    for (int c = 0; c < sys.num_cells(); ++c) u[sys.pressure_dof(c)] = t.y[sys.pressure_dof(c)];
    sys.step_residual(0.0, u.data(), phi, G.data());
    std::vector<double> d(n);
    for (int i = 0; i < n; ++i) d[i] = G[i] - F[i];
    differences.push_back(position_rows_norm(d) / scale);
    std::printf("dt %.4f: max |G_X - F_X| / max |F_X| = %.3e\n", dt, differences.back());
  }
  for (std::size_t k = 0; k + 1 < differences.size(); ++k) {
    const double order = std::log2(differences[k] / differences[k + 1]);
    EXPECT_GT(order, 0.9);
    EXPECT_LT(order, 1.1);
  }
  EXPECT_LT(differences.back(), 0.05);
}
