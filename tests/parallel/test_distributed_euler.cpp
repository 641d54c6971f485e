// The semi-implicit Euler reference on distributed cells (run under mpirun with 1, 2 and 3
// ranks): its steps equal the serial scheme's (direct solver) to the Newton tolerance, since
// both solve the same step equations exactly — the distributed Krylov solve changes how, not
// what.
#include <gtest/gtest.h>
#include <mpi.h>

#include "integrators/semi_implicit_euler.hpp"
#include "parallel/distributed_euler.hpp"
#include "support/distributed_test_systems.hpp"

using namespace activesurf;
using namespace activesurf::testing;

class DistributedEulerSteps : public ::testing::TestWithParam<OwnedBlocks> {};

TEST_P(DistributedEulerSteps, EqualTheSerialSchemesStepsOnAnAdheringCluster) {
  TestSystem t = make_test_system(square_of_four(), 1, true);
  Distributed d = distribute(t);
  EulerOptions o;
  o.dt = 0.01;
  o.linear_solver.distributed_blocks = GetParam();
  EulerOptions serial_options = o;
  serial_options.linear_solver.kind = LinearSolverKind::klu;
  SemiImplicitEuler serial(*t.system, serial_options);
  serial.set_event_functions({[&](const double* y) { return t.system->contact_margin(y); }});
  serial.initialize(0.0, t.y);
  DistributedEuler parallel(*d.system, o);
  parallel.set_event_functions({[&](const double* y) { return d.system->contact_margin(y); }});
  parallel.initialize(0.0, d.y);
  EXPECT_LT(owned_rows_difference(*t.system, *d.system, serial.state(), parallel.state()), 1e-9)
      << "the instantaneous flow's pressures";
  for (double T : {0.03, 0.1}) {
    while (serial.advance_to(T)) t.system->update_contacts(serial.state().data());
    while (parallel.advance_to(T)) d.system->update_contacts(parallel.state().data());
    double moved = 0;
    for (std::size_t i = 0; i < t.y.size(); ++i) moved = std::max(moved, std::abs(serial.state()[i] - t.y[i]));
    const double diff = owned_rows_difference(*t.system, *d.system, serial.state(), parallel.state());
    const double rate_diff =
        owned_rows_difference(*t.system, *d.system, serial.state_derivative(), parallel.state_derivative());
    if (rank() == 0) std::printf("t = %.2f: moved %.3e, distributed - serial %.3e (rates %.3e)\n", T, moved, diff, rate_diff);
    EXPECT_GT(moved, 1e-3);
    EXPECT_LT(diff, 1e-8 * moved) << "at t = " << T;
    EXPECT_LT(rate_diff, 1e-6) << "at t = " << T;
    EXPECT_DOUBLE_EQ(parallel.time(), T);
  }
  const SolverStatistics s = parallel.statistics();
  EXPECT_EQ(s.steps, serial.statistics().steps);
  EXPECT_EQ(s.jacobian_evaluations, s.nonlinear_iterations) << "exact Newton: a new Jacobian every iteration";
  if (rank() == 0) std::printf("distributed: %s\nserial: %s\n", s.summary().c_str(), serial.statistics().summary().c_str());
}

INSTANTIATE_TEST_SUITE_P(Preconditioners, DistributedEulerSteps, ::testing::ValuesIn(distributed_preconditioners()),
                         [](const auto& p) { return owned_blocks_name(p.param); });
