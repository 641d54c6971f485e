// Cells distributed over MPI ranks (run by ctest under mpirun with 1, 2 and 3 ranks): the
// owned rows of the distributed residual and Jacobian products equal the serial system's to
// round-off, whichever rank a cell's neighbours live on; ranks without cells take part; the
// partition is balanced and deterministic.
#include <gtest/gtest.h>
#include <mpi.h>

#include <numeric>

#include "parallel/cell_partition.hpp"
#include "parallel/distributed_system.hpp"
#include "support/test_systems.hpp"

using namespace activesurf;
using activesurf::testing::make_test_system;
using activesurf::testing::TestSystem;

namespace {

int world_size() {
  int n = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

struct Distributed {
  std::unique_ptr<DistributedSystem> system;
  std::vector<double> y, yp;  // owned parts of the serial state
};

// The serial test system distributed over the world's ranks, partitioned along its contacts.
Distributed distribute(const TestSystem& t) {
  const MechanicsSystem& s = *t.system;
  std::vector<CellModel> models;
  std::vector<int> weights;
  for (int c = 0; c < s.num_cells(); ++c) {
    models.push_back(s.cell(c));
    weights.push_back(s.cell(c).num_vertices());
  }
  std::vector<std::pair<int, int>> contacts;
  for (const auto& p : s.contacts()) contacts.push_back({p.cell_i, p.cell_j});
  Distributed d;
  d.system = std::make_unique<DistributedSystem>(MPI_COMM_WORLD, models, partition_cells(weights, contacts, world_size()),
                                                 activesurf::testing::test_adhesion_model());
  for (int c : d.system->owned_cells()) {
    d.y.insert(d.y.end(), t.y.begin() + s.first_dof(c), t.y.begin() + s.first_dof(c) + s.cell(c).num_dofs());
    d.yp.insert(d.yp.end(), t.yp.begin() + s.first_dof(c), t.yp.begin() + s.first_dof(c) + s.cell(c).num_dofs());
  }
  d.system->update_contacts(d.y.data(), true);
  return d;
}

// Largest difference between the owned rows `distributed` and the serial rows `serial`,
// relative to the largest serial entry.
double owned_rows_difference(const MechanicsSystem& serial, const DistributedSystem& d, const std::vector<double>& full,
                             const std::vector<double>& owned) {
  double scale = 0, diff = 0;
  for (double v : full) scale = std::max(scale, std::abs(v));
  for (std::size_t k = 0; k < d.owned_cells().size(); ++k) {
    const int c = d.owned_cells()[k];
    for (int i = 0; i < serial.cell(c).num_dofs(); ++i)
      diff = std::max(diff, std::abs(owned[d.owned_offset(static_cast<int>(k)) + i] - full[serial.first_dof(c) + i]));
  }
  MPI_Allreduce(MPI_IN_PLACE, &diff, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return diff / scale;
}

int total_ghosts(const DistributedSystem& d) {
  int n = static_cast<int>(d.ghost_cells().size());
  MPI_Allreduce(MPI_IN_PLACE, &n, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  return n;
}

const std::vector<Eigen::Vector3d> kSquareOfFour = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2.25, 0, 0),
                                                    Eigen::Vector3d(0, 2.25, 0), Eigen::Vector3d(2.25, 2.25, 0)};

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

TEST(DistributedSystem, OwnedResidualRowsEqualTheSerialResidual) {
  const TestSystem t = make_test_system(kSquareOfFour, 1, true);
  ASSERT_FALSE(t.system->contacts().empty());
  Distributed d = distribute(t);
  if (world_size() > 1) {
    EXPECT_GT(total_ghosts(*d.system), 0) << "no neighbour lives on another rank: nothing tested";
  }
  std::vector<double> F(t.y.size()), Fd(d.system->owned_size());
  t.system->residual(0.3, t.y.data(), t.yp.data(), F.data());
  d.system->residual(0.3, d.y.data(), d.yp.data(), Fd.data());
  EXPECT_LT(owned_rows_difference(*t.system, *d.system, F, Fd), 1e-13);
}

TEST(DistributedSystem, OwnedRowsOfJacobianProductsEqualTheSerialOnes) {
  const TestSystem t = make_test_system(kSquareOfFour, 1, true);
  Distributed d = distribute(t);
  const MechanicsSystem& s = *t.system;
  std::vector<double> values(s.pattern().nnz());
  s.matrix(0.3, t.y.data(), t.yp.data(), 1.0, 4.0, values.data());
  const Eigen::MatrixXd A = activesurf::testing::dense(s.pattern(), values);
  Eigen::VectorXd v(s.size());
  for (int i = 0; i < s.size(); ++i) v[i] = std::sin(0.37 * i + 0.2);
  const Eigen::VectorXd Av = A * v;
  std::vector<double> v_owned;
  for (int c : d.system->owned_cells())
    v_owned.insert(v_owned.end(), v.data() + s.first_dof(c), v.data() + s.first_dof(c) + s.cell(c).num_dofs());
  std::vector<double> w(d.system->owned_size());
  d.system->assemble_matrix(0.3, d.y.data(), d.yp.data(), 1.0, 4.0);
  d.system->multiply(v_owned.data(), w.data());
  EXPECT_LT(owned_rows_difference(s, *d.system, std::vector<double>(Av.data(), Av.data() + Av.size()), w), 1e-13);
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
  EXPECT_LT(owned_rows_difference(*t.system, *d.system, F, Fd), 1e-13);
  // Pull the second cell out of range: after the (global) contact update no ghosts remain.
  const int second = t.system->first_dof(1);
  for (int a = 0; a < t.system->cell(1).num_vertices(); ++a) t.y[second + 3 * a] += 3.0;
  t.system->update_contacts(t.y.data(), true);
  ASSERT_TRUE(t.system->contacts().empty());
  d.y.clear();
  for (int c : d.system->owned_cells())
    d.y.insert(d.y.end(), t.y.begin() + t.system->first_dof(c), t.y.begin() + t.system->first_dof(c) + t.system->cell(c).num_dofs());
  EXPECT_LT(d.system->contact_margin(d.y.data()), 0) << "the move expired every rank's contact list";
  d.system->update_contacts(d.y.data());
  EXPECT_EQ(total_ghosts(*d.system), 0);
  t.system->residual(0.0, t.y.data(), t.yp.data(), F.data());
  d.system->residual(0.0, d.y.data(), d.yp.data(), Fd.data());
  EXPECT_LT(owned_rows_difference(*t.system, *d.system, F, Fd), 1e-13);
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  // One report: rank 0's (every rank asserts; any failure fails the exit code below).
  if (rank != 0) delete ::testing::UnitTest::GetInstance()->listeners().Release(
      ::testing::UnitTest::GetInstance()->listeners().default_result_printer());
  int failed = RUN_ALL_TESTS();
  MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return failed;
}
