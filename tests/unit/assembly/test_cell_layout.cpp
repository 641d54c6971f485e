// Cells as the unit of layout: ids are stable and never reused, adding or removing a cell
// leaves the other cells' residual and Jacobian unchanged, and a state of the wrong size is
// refused with a message that says so.
#include <gtest/gtest.h>

#include "assembly/flow_solve.hpp"
#include "support/test_systems.hpp"

using namespace activesurf;
using activesurf::testing::dense;
using activesurf::testing::make_test_system;

namespace {

struct Evaluation {
  std::vector<double> F;
  Eigen::MatrixXd J;
};

Evaluation evaluate(const MechanicsSystem& sys, const std::vector<double>& y, const std::vector<double>& yp) {
  Evaluation e;
  e.F.resize(sys.size());
  sys.residual(0.3, y.data(), yp.data(), e.F.data());
  std::vector<double> values(sys.pattern().nnz());
  sys.matrix(0.3, y.data(), yp.data(), 1.0, 2.5, values.data());
  e.J = dense(sys.pattern(), values);
  return e;
}

// The unknowns of the cell with id `id` in a state of `sys`.
std::vector<double> cell_part(const MechanicsSystem& sys, CellId id, const std::vector<double>& v) {
  const int c = sys.index_of(id);
  return {v.begin() + sys.first_dof(c), v.begin() + sys.layout().offsets[c + 1]};
}

}  // namespace

TEST(CellLayout, AddingAndRemovingCellsLeavesTheOtherCellsUnchanged) {
  // Two adhering cells; a third far away joins, then the first leaves.
  auto t = make_test_system({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2.25, 0, 0)}, 1, true);
  MechanicsSystem& sys = *t.system;
  ASSERT_FALSE(sys.contacts().empty());
  const CellId a = sys.cell_id(0), b = sys.cell_id(1);
  const Evaluation before = evaluate(sys, t.y, t.yp);
  const auto epoch = sys.layout_epoch();

  auto far = make_test_system({Eigen::Vector3d(0, 6, 0)}, 2, false);
  const CellId c = sys.add_cell(far.system->cell(0));
  EXPECT_GT(c, b);
  EXPECT_NE(sys.layout_epoch(), epoch);
  std::vector<double> y = t.y, yp = t.yp;
  y.insert(y.end(), far.y.begin(), far.y.end());
  yp.insert(yp.end(), far.yp.begin(), far.yp.end());
  sys.update_contacts(y.data(), true);
  const Evaluation with_three = evaluate(sys, y, yp);
  const int n2 = static_cast<int>(t.y.size());
  for (int i = 0; i < n2; ++i) EXPECT_EQ(with_three.F[i], before.F[i]) << i;
  EXPECT_EQ(with_three.J.topLeftCorner(n2, n2), before.J);
  EXPECT_TRUE(with_three.J.topRightCorner(n2, sys.size() - n2).isZero(0));

  // Remove the first cell: the second now interacts with nobody, the third is as it was alone.
  sys.remove_cell(a);
  EXPECT_THROW(sys.index_of(a), std::out_of_range);
  std::vector<double> y2 = cell_part(sys, b, y), yp2 = cell_part(sys, b, yp);  // b and c remain, in order
  const auto yc = far.y, ypc = far.yp;
  y2.insert(y2.end(), yc.begin(), yc.end());
  yp2.insert(yp2.end(), ypc.begin(), ypc.end());
  ASSERT_EQ(static_cast<int>(y2.size()), sys.size());
  sys.update_contacts(y2.data(), true);
  EXPECT_TRUE(sys.contacts().empty());
  const Evaluation after = evaluate(sys, y2, yp2);
  const Evaluation alone = evaluate(*far.system, far.y, far.yp);
  const int nb = sys.layout().offsets[1], nc = sys.size() - nb;
  for (int i = 0; i < nc; ++i) EXPECT_EQ(after.F[nb + i], alone.F[i]);
  EXPECT_EQ(after.J.bottomRightCorner(nc, nc), alone.J);
  // Cell b's own block lost exactly the adhesion it had with a: compare with b alone.
  auto b_alone = make_test_system({}, 1, false);
  b_alone.system->add_cell(sys.cell(0));
  const std::vector<double> yb(y2.begin(), y2.begin() + nb), ypb(yp2.begin(), yp2.begin() + nb);
  const Evaluation only_b = evaluate(*b_alone.system, yb, ypb);
  for (int i = 0; i < nb; ++i) EXPECT_EQ(after.F[i], only_b.F[i]);
  EXPECT_EQ(after.J.topLeftCorner(nb, nb), only_b.J);

  // Ids are never reused: an id below the next free one is refused, the next one is new.
  EXPECT_THROW(sys.add_cell(far.system->cell(0), a), std::invalid_argument);
  EXPECT_GT(sys.add_cell(far.system->cell(0)), c);
}

TEST(CellLayout, AStateOfTheWrongSizeIsRefusedWithAClearMessage) {
  auto t = make_test_system({Eigen::Vector3d(0, 0, 0)}, 1, false);
  SundialsContext ctx;
  std::vector<double> y = t.y;
  y.pop_back();
  try {
    solve_instantaneous_flow(*t.system, 0.0, y, ctx);
    FAIL() << "a state of the wrong size was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(y.size()) + " entries"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(std::to_string(t.system->size()) + " unknowns"), std::string::npos) << e.what();
  }
}
