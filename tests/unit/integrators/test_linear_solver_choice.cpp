// The linear solver is a choice of cost, not of result: IDA and the Euler step give the same
// trajectory with KLU, UMFPACK and the cell-block Krylov solver, for a relaxing spheroid
// and an adhering doublet. And integrators follow the system when cells come and go.
#include <gtest/gtest.h>

#include "integrators/ida_integrator.hpp"
#include "integrators/semi_implicit_euler.hpp"
#include "support/test_systems.hpp"

using namespace activesurf;
using activesurf::testing::make_test_system;

namespace {

activesurf::testing::TestSystem spheroid() {
  auto t = make_test_system({Eigen::Vector3d(0, 0, 0)}, 2, false, 0.0);
  // Stretch the cell along x (volume kept) and impose that volume.
  auto& sys = *t.system;
  for (int a = 0; a < sys.cell(0).num_vertices(); ++a) {
    t.y[3 * a] *= 1.3;
    t.y[3 * a + 1] /= std::sqrt(1.3);
    t.y[3 * a + 2] /= std::sqrt(1.3);
  }
  return t;
}

activesurf::testing::TestSystem doublet() {
  return make_test_system({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2.25, 0, 0)}, 1, true);
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

std::vector<double> ida_run(activesurf::testing::TestSystem& t, LinearSolverKind kind, double T, long* lin_iters) {
  IdaOptions o;
  o.relative_tolerance = 1e-8;
  o.absolute_tolerance = 1e-10;
  o.linear_solver.kind = kind;
  IdaIntegrator ida(*t.system, o);
  if (t.system->has_adhesion())
    ida.set_event_functions({[&](const double* y) { return t.system->contact_margin(y); }});
  ida.initialize(0.0, t.y);
  while (ida.advance_to(T)) t.system->update_contacts(ida.state().data());
  t.system->update_contacts(t.y.data(), true);  // as at the start, for the next run
  if (lin_iters) *lin_iters = ida.statistics().linear_iterations;
  return ida.state();
}

std::vector<double> euler_run(activesurf::testing::TestSystem& t, LinearSolverKind kind, double T) {
  EulerOptions o;
  o.dt = 0.02;
  o.linear_solver.kind = kind;
  SemiImplicitEuler euler(*t.system, o);
  euler.initialize(0.0, t.y);
  euler.advance_to(T);
  return euler.state();
}

}  // namespace

TEST(LinearSolverChoice, IdaTrajectoriesAgreeWithEverySolver) {
  for (bool adhering : {false, true}) {
    auto t = adhering ? doublet() : spheroid();
    const double T = adhering ? 0.1 : 0.5;
    const auto klu = ida_run(t, LinearSolverKind::klu, T, nullptr);
    const double moved = max_difference(klu, t.y);
    ASSERT_GT(moved, 1e-3);
    for (auto kind : {LinearSolverKind::umfpack, LinearSolverKind::krylov}) {
      long iters = 0;
      const auto other = ida_run(t, kind, T, &iters);
      const double d = max_difference(other, klu);
      std::printf("%s, %s: max |y - y_klu| = %.2e (moved %.2e; %ld Krylov iterations)\n",
                  adhering ? "doublet" : "spheroid", linear_solver_name(kind).c_str(), d, moved, iters);
      EXPECT_LT(d, 1e-5 * moved);
      if (kind == LinearSolverKind::krylov) {
        EXPECT_GT(iters, 0);
      }
    }
  }
}

TEST(LinearSolverChoice, EulerStepsAgreeWithEverySolver) {
  auto t = doublet();
  const auto klu = euler_run(t, LinearSolverKind::klu, 0.06);
  // The doublet adheres and its control points move: agreeing states are not two copies of the
  // initial one (the pressures, which start at 0, are left out of the measure).
  const std::vector<double> mask = t.system->differential_mask();
  double moved = 0;
  for (std::size_t i = 0; i < klu.size(); ++i)
    if (mask[i] == 1) moved = std::max(moved, std::abs(klu[i] - t.y[i]));
  ASSERT_GT(moved, 1e-4);
  for (auto kind : {LinearSolverKind::umfpack, LinearSolverKind::krylov}) {
    const double d = max_difference(euler_run(t, kind, 0.06), klu);
    std::printf("Euler, %s: max |y - y_klu| = %.2e (moved %.2e)\n", linear_solver_name(kind).c_str(), d, moved);
    EXPECT_LT(d, 1e-6 * moved) << linear_solver_name(kind);
  }
}

TEST(LinearSolverChoice, IntegratorsRebuildWhenCellsChangeAndRefuseStaleStates) {
  auto t = spheroid();
  IdaOptions o;
  o.linear_solver.kind = LinearSolverKind::umfpack;
  IdaIntegrator ida(*t.system, o);
  ida.initialize(0.0, t.y);
  ida.advance_to(0.1);
  // A second cell joins far away: advancing without a new initial state is refused ...
  auto other = make_test_system({Eigen::Vector3d(5, 0, 0)}, 1, false);
  t.system->add_cell(other.system->cell(0));
  EXPECT_THROW(ida.advance_to(0.2), SolverError);
  // ... and so is a state of the old size ...
  EXPECT_THROW(ida.initialize(0.1, ida.state()), std::invalid_argument);
  // ... while the new state restarts IDA, and the first cell goes on as if alone.
  std::vector<double> y = ida.state();
  y.insert(y.end(), other.y.begin(), other.y.end());
  ida.initialize(0.1, y);
  ida.advance_to(0.3);
  auto alone = spheroid();
  IdaIntegrator ref(*alone.system, o);
  ref.initialize(0.0, alone.y);
  ref.advance_to(0.1);
  ref.initialize(0.1, ref.state());
  ref.advance_to(0.3);
  const int n = alone.system->size();
  EXPECT_LT(max_difference(std::vector<double>(ida.state().begin(), ida.state().begin() + n), ref.state()), 1e-6);
  EXPECT_GT(ida.statistics().steps, 0);
}
