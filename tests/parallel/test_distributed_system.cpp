// Cells distributed over MPI ranks (run by ctest under mpirun with 1, 2 and 3 ranks): the
// owned rows of the distributed residual and Jacobian products equal the serial system's to
// round-off, whichever rank a cell's neighbours live on; ranks without cells take part; the
// partition is balanced and deterministic; the rank-block preconditioner inverts the owned block;
// the overlapping cell blocks are the serial ones on every partition; the intersection guard
// finds on the owners what the serial search finds.
#include <gtest/gtest.h>
#include <mpi.h>

#include <numeric>
#include <stdexcept>
#include <string>

#include "assembly/overlapping_blocks.hpp"
#include "parallel/cell_partition.hpp"
#include "parallel/distributed_cell_schwarz.hpp"
#include "parallel/distributed_support.hpp"
#include "parallel/owned_preconditioner.hpp"
#include "support/distributed_test_systems.hpp"

using namespace activesurf;
using namespace activesurf::testing;

namespace {

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace


TEST(CellPartition, EveryCellHasARankAndTheWeightsAreBalanced) {
  const std::vector<int> weights = {42, 42, 162, 42, 42, 162, 42, 42};
  std::vector<std::pair<int, int>> chain;
  for (int i = 0; i + 1 < 8; ++i) chain.push_back({i, i + 1});
  for (int ranks : {1, 2, 3, 4}) {
    const auto owner = partition_cells(weights, chain, ranks);
    ASSERT_EQ(owner.size(), weights.size());
    std::vector<int> load(ranks, 0);
    for (std::size_t c = 0; c < owner.size(); ++c) {
      ASSERT_GE(owner[c], 0);
      ASSERT_LT(owner[c], ranks);
      load[owner[c]] += weights[c];
    }
    const double mean = std::accumulate(weights.begin(), weights.end(), 0.0) / ranks;
    for (int l : load) {
      EXPECT_GT(l, 0) << ranks << " ranks";
      EXPECT_LE(l, mean + 162) << ranks << " ranks";  // within one cell of the mean
    }
    EXPECT_EQ(partition_cells(weights, chain, ranks), owner) << "deterministic";
  }
  // More ranks than cells: one cell each, the other ranks empty.
  EXPECT_EQ(partition_cells({10, 20}, {{0, 1}}, 5), (std::vector<int>{0, 1}));
  EXPECT_EQ(partition_contiguous({1, 1, 1, 1}, 2), (std::vector<int>{0, 0, 1, 1}));
}

TEST(CellPartition, RebalancesOnlyWhenTheContactGraphMovedAwayFromThePartition) {
  const std::vector<int> weights(8, 42);
  std::vector<std::pair<int, int>> chain, rungs;
  for (int i = 0; i + 1 < 8; ++i) chain.push_back({i, i + 1});
  for (int i = 0; i < 4; ++i) rungs.push_back({i, i + 4});  // the chain folded in two
  const std::vector<int> halves = {0, 0, 0, 0, 1, 1, 1, 1};
  const PartitionQuality q = partition_quality(halves, weights, rungs, 2);
  EXPECT_EQ(q.cut, 4);
  EXPECT_DOUBLE_EQ(q.imbalance, 1.0);
  EXPECT_DOUBLE_EQ(partition_quality({0, 0, 0, 0, 0, 0, 1, 1}, weights, chain, 2).imbalance, 1.5);
  EXPECT_FALSE(better_partition(partition_cells(weights, chain, 2), weights, chain, 2)) << "the graph did not change";
  EXPECT_FALSE(better_partition(halves, weights, chain, 2)) << "cutting the chain once is as good as it gets";
  const auto moved = better_partition(halves, weights, rungs, 2);
  ASSERT_TRUE(moved) << "the fold cuts every contact";
  EXPECT_EQ(partition_quality(*moved, weights, rungs, 2).cut, 0);
  EXPECT_LE(partition_quality(*moved, weights, rungs, 2).imbalance, 1.1);
  // A badly balanced partition of an unchanged graph is rebalanced.
  EXPECT_TRUE(better_partition({0, 0, 0, 0, 0, 0, 1, 1}, weights, chain, 2));
}

TEST(DistributedSystem, OwnedResidualRowsEqualTheSerialResidual) {
  const TestSystem t = make_test_system(square_of_four(), 1, true);
  ASSERT_FALSE(t.system->contacts().empty());
  Distributed d = distribute(t);
  if (world_size() > 1) {
    EXPECT_GT(total_ghosts(*d.system), 0) << "no neighbour lives on another rank: nothing tested";
  }
  std::vector<double> F(t.y.size()), Fd(d.system->owned_size());
  t.system->residual(0.3, t.y.data(), t.yp.data(), F.data());
  d.system->residual(0.3, d.y.data(), d.yp.data(), Fd.data());
  EXPECT_LT(owned_rows_difference(*t.system, *d.system, F, Fd), 1e-13 * max_abs(F));
}

TEST(DistributedSystem, OwnedRowsOfJacobianProductsEqualTheSerialOnes) {
  const TestSystem t = make_test_system(square_of_four(), 1, true);
  Distributed d = distribute(t);
  const MechanicsSystem& s = *t.system;
  std::vector<double> values(s.pattern().nnz());
  s.matrix(0.3, t.y.data(), t.yp.data(), 1.0, 4.0, values.data());
  const Eigen::MatrixXd A = activesurf::testing::dense(s.pattern(), values);
  Eigen::VectorXd v(s.size());
  for (int i = 0; i < s.size(); ++i) v[i] = std::sin(0.37 * i + 0.2);
  const Eigen::VectorXd Av = A * v;
  const std::vector<double> v_owned = owned_part(s, *d.system, v.data());
  std::vector<double> w(d.system->owned_size());
  std::vector<double> Ad;
  d.system->matrix(0.3, d.y.data(), d.yp.data(), 1.0, 4.0, Ad);
  d.system->multiply(Ad, nullptr, 0.0, v_owned.data(), w.data());
  const std::vector<double> expected(Av.data(), Av.data() + Av.size());
  EXPECT_LT(owned_rows_difference(s, *d.system, expected, w), 1e-13 * max_abs(expected));
}

TEST(DistributedSystem, RanksWithoutCellsTakePartAndGhostsFollowTheContacts) {
  // Two cells on up to three ranks: a rank may own nothing.
  TestSystem t = make_test_system({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2.25, 0, 0)}, 1, true);
  Distributed d = distribute(t);
  if (world_size() >= 2) {
    EXPECT_EQ(total_ghosts(*d.system), 2) << "each cell is the other's ghost";
  }
  std::vector<double> F(t.y.size()), Fd(d.system->owned_size());
  t.system->residual(0.0, t.y.data(), t.yp.data(), F.data());
  d.system->residual(0.0, d.y.data(), d.yp.data(), Fd.data());
  EXPECT_LT(owned_rows_difference(*t.system, *d.system, F, Fd), 1e-13 * max_abs(F));
  // Pull the second cell out of range: after the (global) contact update no ghosts remain.
  const int second = t.system->first_dof(1);
  for (int a = 0; a < t.system->cell(1).num_vertices(); ++a) t.y[second + 3 * a] += 3.0;
  t.system->update_contacts(t.y.data(), true);
  ASSERT_TRUE(t.system->contacts().empty());
  d.y = owned_part(*t.system, *d.system, t.y.data());
  EXPECT_LT(d.system->contact_margin(d.y.data()), 0) << "the move expired every rank's contact list";
  d.system->update_contacts(d.y.data());
  EXPECT_EQ(total_ghosts(*d.system), 0);
  t.system->residual(0.0, t.y.data(), t.yp.data(), F.data());
  d.system->residual(0.0, d.y.data(), d.yp.data(), Fd.data());
  EXPECT_LT(owned_rows_difference(*t.system, *d.system, F, Fd), 1e-13 * max_abs(F));
}

// A contact change carries a matrix's values onto the new pattern by global column: the
// carried matrix is the old state's matrix assembled on the new pattern, whose new entries (a
// contact out of range at the old state) are 0 — also where a new ghost comes before an old
// one in the local numbering and shifts its columns (2 ranks: rank 0 owns cell 0, whose ghost
// cell 2 is joined by cell 1).
TEST(DistributedSystem, ValuesCarriedAcrossAContactChangeAreTheOldStatesMatrixOnTheNewPattern) {
  // Cells 0 and 2 adhere; cell 1 starts far away, then comes to adhere to cell 0's other side.
  TestSystem t = make_test_system({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 0, 0), Eigen::Vector3d(2.25, 0, 0)},
                                  1, true);
  const int last = world_size() - 1;
  auto d = distribute_cells(MPI_COMM_WORLD, *t.system, {0, std::min(1, last), std::min(2, last)});
  const std::vector<double> y_old = owned_part(*t.system, *d, t.y.data()), yp = owned_part(*t.system, *d, t.yp.data());
  d->update_contacts(y_old.data(), true);
  const long epoch = d->pattern_epoch();
  const auto owned_nnz = [&] { return d->local().pattern().row_ptr[d->owned_size()]; };
  const auto nnz_before = owned_nnz();
  std::vector<double> A, B;
  d->matrix(0.3, y_old.data(), yp.data(), 1.0, 0.0, A);
  d->matrix(0.3, y_old.data(), yp.data(), 0.0, 1.0, B);

  std::vector<double> moved = t.y;
  for (int a = 0; a < t.system->cell(1).num_vertices(); ++a) moved[t.system->first_dof(1) + 3 * a] -= 12.25;
  const std::vector<double> y_new = owned_part(*t.system, *d, moved.data());
  d->update_contacts(y_new.data());
  // EXPECT, not ASSERT, up to the last collective call: a rank leaving early would leave the
  // others waiting.
  if (rank() == 0) {
    EXPECT_EQ(d->pattern_epoch(), epoch + 1);
    EXPECT_GT(owned_nnz(), nnz_before) << "cell 0 gained no contact: nothing to carry";
    if (world_size() == 2) {
      EXPECT_EQ(d->ghost_cells(), (std::vector<int>{1, 2}));
    }
  }
  EXPECT_TRUE(d->carry_over(epoch, {&A, &B}));
  std::vector<double> A_fresh, B_fresh;
  d->matrix(0.3, y_old.data(), yp.data(), 1.0, 0.0, A_fresh);
  d->matrix(0.3, y_old.data(), yp.data(), 0.0, 1.0, B_fresh);
  const bool same_sizes = A.size() == A_fresh.size() && B.size() == B_fresh.size();
  EXPECT_TRUE(same_sizes) << "the carried values are not on the new pattern";
  double diff = 0, size = 0;
  for (sunindextype e = 0; same_sizes && e < owned_nnz(); ++e) {
    diff = std::max({diff, std::abs(A[e] - A_fresh[e]), std::abs(B[e] - B_fresh[e])});
    size = std::max({size, std::abs(A_fresh[e]), std::abs(B_fresh[e])});
  }
  MPI_Allreduce(MPI_IN_PLACE, &diff, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &size, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_GT(size, 0);
  EXPECT_LT(diff, 1e-13 * size);

  // Two changes later the values are too old to carry.
  const long carried = d->pattern_epoch();
  d->update_contacts(y_old.data());
  d->update_contacts(y_new.data());
  if (d->pattern_epoch() > carried + 1) {
    EXPECT_FALSE(d->carry_over(carried, {&A}));
  }
}

TEST(OwnedPreconditioner, TheRankBlockInvertsTheOwnedRowsAndColumns) {
  const TestSystem t = make_test_system(square_of_four(), 1, true);
  Distributed d = distribute(t);
  std::vector<double> A;
  d.system->matrix(0.3, d.y.data(), d.yp.data(), 1.0, 4.0, A);
  OwnedPreconditioner P(OwnedBlocks::rank);
  ASSERT_TRUE(P.factor(*d.system, A));
  const int n = d.system->owned_size();
  std::vector<double> r(n), z(n), w(n, 0.0);
  for (int i = 0; i < n; ++i) r[i] = std::sin(0.3 * i + 0.1);
  P.solve(r.data(), z.data());
  // The owned-by-owned block times z gives r back ...
  const SparsePattern& p = d.system->local().pattern();
  for (int i = 0; i < n; ++i)
    for (auto e = p.row_ptr[i]; e < p.row_ptr[i + 1]; ++e)
      if (p.cols[e] < n) w[i] += A[e] * z[p.cols[e]];
  double diff = 0;
  for (int i = 0; i < n; ++i) diff = std::max(diff, std::abs(w[i] - r[i]));
  EXPECT_LT(diff, 1e-9);
  // ... and on one rank that block is the whole matrix: the exact inverse.
  if (world_size() == 1) {
    d.system->multiply(A, nullptr, 0.0, z.data(), w.data());
    for (int i = 0; i < n; ++i) EXPECT_NEAR(w[i], r[i], 1e-9);
  }
}

// The distributed restricted additive Schwarz is the serial one (OverlappingCellBlocks(1)):
// the same subdomains, the same z = M^-1 r, wherever the neighbours' rows live — and not
// block Jacobi (which would pass the first comparison only if the overlap were empty).
TEST(DistributedCellSchwarz, IsTheSerialOverlappingPreconditionerOnEveryPartition) {
  const TestSystem t = make_test_system(square_of_four(), 1, true);
  Distributed d = distribute(t);
  if (world_size() > 1) {
    EXPECT_GT(total_ghosts(*d.system), 0) << "no neighbour lives on another rank: nothing fetched";
  }
  const MechanicsSystem& s = *t.system;
  std::vector<double> values(s.pattern().nnz());
  s.matrix(0.3, t.y.data(), t.yp.data(), 1.0, 4.0, values.data());
  OverlappingCellBlocks serial(1);
  ASSERT_TRUE(serial.factor(s.block_pattern(), values.data()));
  std::vector<double> r(s.size()), z(s.size());
  for (int i = 0; i < s.size(); ++i) r[i] = std::sin(0.37 * i + 0.2);
  serial.solve(r.data(), z.data());

  std::vector<double> A;
  d.system->matrix(0.3, d.y.data(), d.yp.data(), 1.0, 4.0, A);
  DistributedCellSchwarz P;
  ASSERT_FALSE(failed_on_any_rank(MPI_COMM_WORLD, P.factor(*d.system, A)));
  for (std::size_t k = 0; k < d.system->owned_cells().size(); ++k)
    EXPECT_EQ(P.subdomain_size(static_cast<int>(k)), serial.subdomain_size(d.system->owned_cells()[k])) << "cell " << k;
  const std::vector<double> r_owned = owned_part(s, *d.system, r.data());
  std::vector<double> z_owned(d.system->owned_size());
  P.solve(r_owned.data(), z_owned.data());
  EXPECT_LT(owned_rows_difference(s, *d.system, z, z_owned), 1e-10 * max_abs(z));

  OwnedPreconditioner jacobi(OwnedBlocks::cells);
  ASSERT_FALSE(failed_on_any_rank(MPI_COMM_WORLD, jacobi.factor(*d.system, A)));
  jacobi.solve(r_owned.data(), z_owned.data());
  EXPECT_GT(owned_rows_difference(s, *d.system, z, z_owned), 1e-3 * max_abs(z)) << "the overlap changes nothing here";
}

// PETSc's preconditioner (builds with PETSc only). The owned rows reach PETSc in its own
// numbering (each rank's unknowns contiguous, where the global layout interleaves ranks'
// cells): block Jacobi with exact LU must then be our rank block, to round-off — on the
// square of four and on two far-apart pairs, whose ranks own cells {0, 2} and {1, 3}. The
// default, MUMPS's LU of the whole matrix, is exact on every partition; restricted additive
// Schwarz over the ranks' blocks grown by one layer of matrix neighbours is exact on one rank
// and nearer the inverse than the rank block on more.
namespace {

struct Applied {
  std::vector<double> z;
  double miss;  // the largest entry of r - A z over all ranks
};

Applied apply_preconditioner(OwnedPreconditioner& P, Distributed& d, const std::vector<double>& A) {
  const int n = d.system->owned_size();
  std::vector<double> r(n), w(n);
  for (int i = 0; i < n; ++i) r[i] = std::sin(0.3 * i + 0.1 * rank());
  EXPECT_FALSE(failed_on_any_rank(MPI_COMM_WORLD, P.factor(*d.system, A)));
  Applied out{std::vector<double>(n, 0.0), 0.0};
  P.solve(r.data(), out.z.data());
  d.system->multiply(A, nullptr, 0.0, out.z.data(), w.data());
  for (int i = 0; i < n; ++i) out.miss = std::max(out.miss, std::abs(r[i] - w[i]));
  MPI_Allreduce(MPI_IN_PLACE, &out.miss, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

}  // namespace

TEST(PetscPreconditioner, BlockJacobiIsTheRankBlockTheOverlapDoesBetterAndTheDefaultIsExact) {
  if (!petsc_built()) GTEST_SKIP() << "this build has no PETSc";
  const std::vector<Eigen::Vector3d> pairs = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 0, 0),
                                              Eigen::Vector3d(2.25, 0, 0), Eigen::Vector3d(12.25, 0, 0)};
  for (const auto& centres : {square_of_four(), pairs}) {
    const TestSystem t = make_test_system(centres, 1, true);
    Distributed d = distribute(t);
    std::vector<double> A;
    d.system->matrix(0.3, d.y.data(), d.yp.data(), 1.0, 4.0, A);
    OwnedPreconditioner rank_block(OwnedBlocks::rank);
    // UMFPACK, as ours: PETSc's own LU does not pivot, and the pressure rows' diagonal is zero.
    OwnedPreconditioner block_jacobi(OwnedBlocks::petsc,
                                     "-pc_type bjacobi -sub_pc_type lu -sub_pc_factor_mat_solver_type umfpack");
    OwnedPreconditioner schwarz(OwnedBlocks::petsc,
                                "-pc_type gasm -pc_gasm_overlap 1 -sub_pc_type lu -sub_pc_factor_mat_solver_type umfpack");
    OwnedPreconditioner by_default(OwnedBlocks::petsc, LinearSolverOptions{}.petsc_options);
    const Applied by_rank = apply_preconditioner(rank_block, d, A), by_jacobi = apply_preconditioner(block_jacobi, d, A),
                  by_schwarz = apply_preconditioner(schwarz, d, A), exact = apply_preconditioner(by_default, d, A);
    EXPECT_LT(exact.miss, 1e-9) << "the default (a distributed LU) solves exactly on any partition";
    double diff = 0, size = 0;
    for (std::size_t i = 0; i < by_rank.z.size(); ++i) {
      diff = std::max(diff, std::abs(by_jacobi.z[i] - by_rank.z[i]));
      size = std::max(size, std::abs(by_rank.z[i]));
    }
    MPI_Allreduce(MPI_IN_PLACE, &diff, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, &size, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    EXPECT_LT(diff, 1e-9 * size);
    if (centres == pairs) {
      if (world_size() == 2) {
        EXPECT_EQ(d.system->owned_cells()[1] - d.system->owned_cells()[0], 2) << "the ranks' cells interleave";
      }
    } else if (world_size() == 1) {
      EXPECT_LT(by_schwarz.miss, 1e-9);
    } else {
      EXPECT_GT(by_rank.miss, 1e-3) << "no contact is cut: the partition leaves nothing to compare";
      EXPECT_LT(by_schwarz.miss, 0.5 * by_rank.miss);
    }
  }
}

// A PETSc option that PETSc never reads (misspelt) and a preconditioner PETSc does not have
// are errors naming the option, on every rank, not a silently ignored setting or PETSc's
// traceback.
TEST(PetscPreconditioner, RefusesAnUnreadOptionAndAnUnknownTypeByName) {
  if (!petsc_built()) GTEST_SKIP() << "this build has no PETSc";
  if (std::getenv("PETSC_OPTIONS")) GTEST_SKIP() << "PETSC_OPTIONS is set: our options may be overridden";
  const TestSystem t = make_test_system(square_of_four(), 1, true);
  Distributed d = distribute(t);
  std::vector<double> A;
  d.system->matrix(0.3, d.y.data(), d.yp.data(), 1.0, 4.0, A);
  const auto message = [&](const std::string& options) -> std::string {
    OwnedPreconditioner P(OwnedBlocks::petsc, options);
    try {
      P.factor(*d.system, A);
    } catch (const SolverError& e) {
      return e.what();
    }
    return "";
  };
  const auto names = [&](const std::string& options, const std::string& part) {
    const std::string m = message(options);
    EXPECT_NE(m.find(part), std::string::npos) << options << ": " << m;
  };
  names("-pc_type lu -pc_factor_mat_solver_tpye mumps", "did not use -pc_factor_mat_solver_tpye");
  names("-pc_type lu -pc_factor_mat_solver_type nosuch", "solver type nosuch");
  names("-pc_type nosuch", "PC type nosuch");
  EXPECT_EQ(message(LinearSolverOptions{}.petsc_options), "") << "the default's every option is read";
}

// A callback's verdict is the worst of any rank's, the same on all (so no rank goes on
// while another stops): a throw anywhere is fatal (-1) with its message kept where it was
// thrown; a false anywhere, without a throw, recoverable (1); true everywhere, 0.
TEST(CollectiveCallback, EveryRankGetsTheWorstVerdict) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const int last = size - 1;
  std::string error;
  EXPECT_EQ(collective_callback(MPI_COMM_WORLD, error, [] { return true; }), 0);
  EXPECT_TRUE(error.empty());
  EXPECT_EQ(collective_callback(MPI_COMM_WORLD, error, [&] { return rank != last; }), 1);
  EXPECT_EQ(collective_callback(MPI_COMM_WORLD, error, [&] {
              if (rank == last) throw std::runtime_error("a degenerate element");
              return rank != 0;  // and a recoverable false elsewhere (with 3 ranks): the throw wins
            }),
            -1);
  EXPECT_EQ(error.find("a degenerate element") != std::string::npos, rank == last) << error;
}
