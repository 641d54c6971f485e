// IDA on distributed cells (run under mpirun with 1, 2 and 3 ranks): the trajectory of an
// adhering 4-cell cluster equals the serial direct run's to the solvers' tolerance, also when
// the run moves cells between ranks on the way.
#include <gtest/gtest.h>
#include <mpi.h>

#include "integrators/ida_integrator.hpp"
#include "parallel/distributed_ida.hpp"
#include "parallel/replicated_state_integrator.hpp"
#include "support/distributed_test_systems.hpp"

using namespace activesurf;
using namespace activesurf::testing;

class DistributedIda : public ::testing::TestWithParam<OwnedBlocks> {};

// Every preconditioner (the rank's block, each cell's block, the overlapping cell blocks) must
// give the serial trajectory.
TEST_P(DistributedIda, TrajectoryOfAnAdheringClusterEqualsTheSerialDirectRun) {
  TestSystem t = make_test_system(square_of_four(), 1, true);
  Distributed d = distribute(t);
  IdaOptions o;
  o.linear_solver.distributed_blocks = GetParam();
  o.relative_tolerance = 1e-7;
  o.absolute_tolerance = 1e-9;
  IdaOptions serial_options = o;
  serial_options.linear_solver.kind = LinearSolverKind::klu;
  IdaIntegrator serial(*t.system, serial_options);
  serial.set_event_functions({[&](const double* y) { return t.system->contact_margin(y); }});
  serial.initialize(0.0, t.y);
  DistributedIdaIntegrator parallel(*d.system, o);
  parallel.set_event_functions({[&](const double* y) { return d.system->contact_margin(y); }});
  parallel.initialize(0.0, d.y);
  for (double T : {0.05, 0.1, 0.2}) {
    while (serial.advance_to(T)) t.system->update_contacts(serial.state().data());
    while (parallel.advance_to(T)) d.system->update_contacts(parallel.state().data());
    // Positions against the serial run's, relative to how far the serial run moved them.
    double moved = 0;
    for (std::size_t i = 0; i < t.y.size(); ++i) moved = std::max(moved, std::abs(serial.state()[i] - t.y[i]));
    const double diff = owned_rows_difference(*t.system, *d.system, serial.state(), parallel.state());
    if (rank() == 0) std::printf("t = %.2f: moved %.3e, distributed - serial %.3e\n", T, moved, diff);
    EXPECT_GT(moved, 1e-3);
    EXPECT_LT(diff, 1e-5 * moved) << "at t = " << T;  // observed 2e-7 at rtol 1e-7
  }
  const SolverStatistics s = parallel.statistics();
  if (rank() == 0) std::printf("distributed: %s\nserial: %s\n", s.summary().c_str(), serial.statistics().summary().c_str());
  // The contact pattern changed on the way: each change carried the last setup's matrix over
  // for the products (no assembly but at IDA's setups) and kept the factorisation (but the
  // overlap's, made of the changed ghosts, which is set up again).
  EXPECT_GT(d.system->pattern_epoch(), 1) << "no contact change: nothing kept";
  EXPECT_EQ(s.linear_setups, s.jacobian_evaluations);
}

// The consistent start's steps (assembly, factorisation, GMRES) communicate: a failure on one
// rank must be every rank's error, not leave the others waiting in a collective call. The last
// cell (alone on the last rank) is collapsed to a point: no area, so no dissipation, and her
// velocity block is zero.
TEST_P(DistributedIda, ASingularVelocityBlockOnOneRankIsAnErrorOnEveryRank) {
  TestSystem t = make_test_system({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(5, 0, 0)}, 1, true);
  const int last = t.system->num_cells() - 1;
  for (int i = t.system->first_dof(last); i < t.system->first_dof(last) + 3 * t.system->cell(last).num_vertices(); ++i)
    t.y[i] = i % 3 == 0 ? 5.0 : 0.0;
  t.system->update_contacts(t.y.data(), true);
  Distributed d = distribute(t);
  IdaOptions o;
  o.linear_solver.distributed_blocks = GetParam();
  DistributedIdaIntegrator parallel(*d.system, o);
  std::string message;
  try {
    parallel.initialize(0.0, d.y);
  } catch (const SolverError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("singular"), std::string::npos) << "rank " << rank() << ": '" << message << "'";
}

INSTANTIATE_TEST_SUITE_P(Preconditioners, DistributedIda, ::testing::ValuesIn(distributed_preconditioners()),
                         [](const auto& p) { return owned_blocks_name(p.param); });

// Rebalancing mid-run: cells 0-2 and 1-3 adhere in two far-apart pairs; started while the
// whole system's contact list is empty, the cells are cut into index runs {0, 1}, {2, 3} —
// both pairs across ranks. Once the contact list is built, the next advance moves the cells
// (on 2 ranks: each pair on one rank) and restarts; the trajectory stays the serial one.
TEST(ReplicatedState, MovesCellsWhenTheContactGraphDriftsAndKeepsTheSerialTrajectory) {
  const std::vector<Eigen::Vector3d> pairs = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 0, 0),
                                              Eigen::Vector3d(2.25, 0, 0), Eigen::Vector3d(12.25, 0, 0)};
  TestSystem t = make_test_system(pairs, 1, true);
  TestSystem whole = make_test_system(pairs, 1, true);  // the replicated run's own system
  IdaOptions o;
  o.relative_tolerance = 1e-7;
  o.absolute_tolerance = 1e-9;
  IdaOptions serial_options = o;
  serial_options.linear_solver.kind = LinearSolverKind::klu;
  IdaIntegrator serial(*t.system, serial_options);
  serial.set_event_functions({[&](const double* y) { return t.system->contact_margin(y); }});
  serial.initialize(0.0, t.y);

  std::vector<double> apart = whole.y;  // every cell 100 further along x than the last
  for (int c = 0; c < whole.system->num_cells(); ++c)
    for (int a = 0; a < whole.system->cell(c).num_vertices(); ++a) apart[whole.system->first_dof(c) + 3 * a] += 100.0 * c;
  whole.system->update_contacts(apart.data(), true);
  ASSERT_TRUE(whole.system->contacts().empty());
  ReplicatedStateIntegrator replicated(MPI_COMM_WORLD, *whole.system, [&](DistributedSystem& d) {
    return std::make_unique<DistributedIdaIntegrator>(d, o);
  });
  replicated.set_event_functions({[&](const double* y) { return whole.system->contact_margin(y); }});
  replicated.initialize(0.0, whole.y);
  if (world_size() == 2) {
    EXPECT_NE(replicated.distributed().owner(0), replicated.distributed().owner(2));
  }
  whole.system->update_contacts(replicated.state().data(), true);
  for (double T : {0.05, 0.2}) {
    while (serial.advance_to(T)) t.system->update_contacts(serial.state().data());
    while (replicated.advance_to(T)) whole.system->update_contacts(replicated.state().data());
    double moved = 0, diff = 0;
    for (std::size_t i = 0; i < t.y.size(); ++i) {
      moved = std::max(moved, std::abs(serial.state()[i] - t.y[i]));
      diff = std::max(diff, std::abs(serial.state()[i] - replicated.state()[i]));
    }
    if (rank() == 0) std::printf("t = %.2f: moved %.3e, replicated - serial %.3e\n", T, moved, diff);
    EXPECT_GT(moved, 1e-3);
    EXPECT_LT(diff, 1e-5 * moved) << "at t = " << T;
  }
  if (world_size() == 2) {
    EXPECT_EQ(replicated.repartitions(), 1);
    EXPECT_EQ(replicated.distributed().owner(0), replicated.distributed().owner(2));
    EXPECT_EQ(replicated.distributed().owner(1), replicated.distributed().owner(3));
  }
  if (world_size() == 1) {
    EXPECT_EQ(replicated.repartitions(), 0) << "one rank owns every cell";
  }
}
