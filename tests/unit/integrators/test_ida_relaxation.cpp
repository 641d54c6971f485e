// IDA on the mechanics DAE: a prolate spheroid relaxing to a sphere under uniform tension
// with its volume constrained — final shape, Laplace pressure, volume conservation, and the
// gradient-flow identity dE/dt = -2R.
#include <gtest/gtest.h>

#include "assembly/cell_factory.hpp"
#include "geometry/limit_positions.hpp"
#include "integrators/ida_integrator.hpp"

using namespace activesurf;

namespace {

struct Relaxation {
  SphereCell cell;
  std::unique_ptr<MechanicsSystem> system;
  std::vector<double> y0;
};

Relaxation prolate_spheroid(int level, double aspect) {
  CellParameters p;
  p.tension = 1.0;
  p.viscosity = 1.0;
  p.friction = 0.1;  // removes the rigid-motion null space of the viscous dissipation
  p.pressure.tau_volume = 0.05;
  SphereCell cell = make_sphere_cell(level, 1.0, Eigen::Vector3d::Zero(), p);
  // Stretch along x keeping det = 1: the volume is unchanged (affine invariance).
  const Eigen::Vector3d scale(aspect, 1 / std::sqrt(aspect), 1 / std::sqrt(aspect));
  cell.positions = scale.asDiagonal() * cell.positions;
  Relaxation r{std::move(cell), nullptr, {}};
  r.y0.assign(r.cell.positions.data(), r.cell.positions.data() + r.cell.positions.size());
  r.y0.push_back(0.0);
  MechanicsSystem probe({r.cell.model});
  r.cell.model.pressure.target_volume = probe.volume(0, r.y0.data());
  r.system = std::make_unique<MechanicsSystem>(std::vector<CellModel>{r.cell.model});
  return r;
}

// dE/dt = grad E . Xdot and the dissipation 2R = Xdot . M Xdot, from the element terms.
std::pair<double, double> energy_rate_and_dissipation(const CellModel& m, const std::vector<double>& y,
                                                      const std::vector<double>& yp) {
  const int n = m.num_vertices();
  const Eigen::Map<const Eigen::Matrix3Xd> X(y.data(), 3, n), V(yp.data(), 3, n);
  double dE = 0, twoR = 0;
  for (int e = 0; e < m.table->num_elements(); ++e) {
    const auto controls = m.table->controls(e);
    Eigen::VectorXd v(3 * controls.size());
    for (std::size_t a = 0; a < controls.size(); ++a) v.segment<3>(3 * a) = V.col(controls[a]);
    dE += element_derivatives<false>(m.tension, *m.table, e, X).gradient.dot(v);
    twoR += 2 * element_value(m.dissipation, *m.table, e, X, V);
  }
  return {dE, twoR};
}

}  // namespace

TEST(IdaRelaxation, ProlateSpheroidRelaxesToTheLaplaceSphereAlongAGradientFlow) {
  Relaxation r = prolate_spheroid(2, 1.4);
  const MechanicsSystem& sys = *r.system;
  const double V0 = r.cell.model.pressure.target_volume;
  const double R = std::cbrt(3 * V0 / (4 * 3.14159265358979323846));
  IdaIntegrator ida(sys, IdaOptions{.relative_tolerance = 1e-7, .absolute_tolerance = 1e-9});
  ida.initialize(0.0, r.y0);
  double previous_energy = sys.energy(0, ida.state().data());
  double worst_rate_mismatch = 0, worst_volume_drift = 0, first_dissipation = 0;
  for (double t = 0.5; t <= 30.0 + 1e-12; t += 0.5) {
    ida.advance_to(t);
    const double E = sys.energy(0, ida.state().data());
    EXPECT_LT(E, previous_energy + 1e-12) << "energy increased at t = " << t;
    previous_energy = E;
    const auto [dE, twoR] = energy_rate_and_dissipation(sys.cell(0), ida.state(), ida.state_derivative());
    // Relative to the dissipation, floored at 1e-4 of the initial one: once the shape has
    // relaxed, IDA's ydot is accurate only to its tolerance relative to earlier rates.
    if (first_dissipation == 0) first_dissipation = twoR;
    worst_rate_mismatch = std::max(worst_rate_mismatch, std::abs(dE + twoR) / std::max(twoR, 1e-4 * first_dissipation));
    if (twoR > 1e-2 * first_dissipation) {
      EXPECT_LT(std::abs(dE + twoR), 1e-4 * twoR) << "t = " << t;
    }
    worst_volume_drift = std::max(worst_volume_drift, std::abs(sys.volume(0, ida.state().data()) / V0 - 1));
  }
  std::printf("%s\nworst |dE/dt + 2R| / 2R = %.2e, worst volume drift %.2e\n", ida.statistics().summary().c_str(),
              worst_rate_mismatch, worst_volume_drift);
  EXPECT_LT(worst_rate_mismatch, 3e-3);  // limited by IDA's tolerance (1e-7) late in the relaxation
  EXPECT_LT(worst_volume_drift, 1e-6);

  // Final state: a sphere of the same volume, at the Laplace pressure.
  const int n = sys.cell(0).num_vertices();
  const Eigen::Map<const Eigen::Matrix3Xd> X(ida.state().data(), 3, n);
  const Eigen::Matrix3Xd L = limit_positions(*sys.cell(0).mesh, X);
  const Eigen::Vector3d c = L.rowwise().mean();
  double max_dev = 0;
  for (int a = 0; a < n; ++a) max_dev = std::max(max_dev, std::abs((L.col(a) - c).norm() / R - 1));
  const double P = ida.state()[sys.pressure_dof(0)];
  std::printf("final max |r/R - 1| = %.2e, P = %.6f (2 gamma / R = %.6f)\n", max_dev, P, 2 / R);
  EXPECT_LT(max_dev, 2e-3);
  EXPECT_NEAR(P, 2 / R, 2e-3 * 2 / R);
}
