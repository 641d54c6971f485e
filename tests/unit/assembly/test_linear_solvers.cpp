// The linear solvers behind the factory: each solves the Jacobian system of an adhering
// doublet; the cell-block preconditioned Krylov solver is exact for isolated cells (one
// iteration) and needs few iterations for the adhesion coupling; restricted additive Schwarz
// over the cells (OverlappingCellBlocks) is exact where its subdomains cover the coupling and
// takes fewer iterations than block Jacobi where they do not.
#include <gtest/gtest.h>

#include "assembly/flow_solve.hpp"
#include "assembly/linear_solvers.hpp"
#include "assembly/overlapping_blocks.hpp"
#include "support/test_systems.hpp"

using namespace activesurf;
using activesurf::testing::make_test_system;

namespace {

struct Solve {
  double relative_residual;
  int iterations;
};

// Solves J x = b for IDA's Jacobian (alpha = 1, beta = c_j) with the given solver kind.
Solve solve_jacobian_system(const activesurf::testing::TestSystem& t, LinearSolverKind kind, double tol,
                            int overlap = 0) {
  const MechanicsSystem& sys = *t.system;
  SundialsContext ctx;
  VectorHandle x(sys.size(), ctx), b(sys.size(), ctx), r(sys.size(), ctx);
  LinearSolverOptions options;
  options.kind = kind;
  options.krylov_overlap = overlap;
  LinearSolverSlot slot(options, ctx);
  slot.update(sys, x.v);
  EXPECT_EQ(slot.kind(), kind);
  sys.matrix(0.0, t.y.data(), t.yp.data(), 1.0, 4.0, SUNSparseMatrix_Data(slot.matrix()));
  for (int i = 0; i < sys.size(); ++i) b.data()[i] = std::sin(0.3 * i + 0.1);
  N_VConst(0.0, x.v);
  EXPECT_EQ(SUNLinSolInitialize(slot.solver()), 0);
  EXPECT_EQ(SUNLinSolSetup(slot.solver(), slot.matrix()), 0);
  EXPECT_EQ(SUNLinSolSolve(slot.solver(), slot.matrix(), x.v, b.v, tol), 0);
  SUNMatMatvec(slot.matrix(), x.v, r.v);
  N_VLinearSum(1.0, r.v, -1.0, b.v, r.v);
  const int iterations = SUNLinSolGetType(slot.solver()) == SUNLINEARSOLVER_DIRECT ? 0 : SUNLinSolNumIters(slot.solver());
  return {std::sqrt(N_VDotProd(r.v, r.v) / N_VDotProd(b.v, b.v)), iterations};
}

}  // namespace

TEST(LinearSolvers, EverySolverSolvesTheJacobianSystemOfAnAdheringDoublet) {
  const auto t = make_test_system({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2.25, 0, 0)}, 1, true);
  ASSERT_FALSE(t.system->contacts().empty());
  ASSERT_FALSE(t.system->block_pattern()->couplings().empty());
  for (auto kind : {LinearSolverKind::klu, LinearSolverKind::umfpack}) {
    const Solve s = solve_jacobian_system(t, kind, 0.0);
    EXPECT_LT(s.relative_residual, 1e-12) << linear_solver_name(kind);
  }
  // GMRES stops at a 2-norm residual below tol (no scaling vectors set here).
  const double tol = 1e-10 * std::sqrt(static_cast<double>(t.system->size()));
  const Solve k = solve_jacobian_system(t, LinearSolverKind::krylov, tol);
  EXPECT_LT(k.relative_residual, 1e-9);
  std::printf("krylov: %d iterations with adhesion coupling (relative residual %.1e)\n", k.iterations, k.relative_residual);
  EXPECT_GE(k.iterations, 2);  // the coupling is not in the preconditioner ...
  EXPECT_LE(k.iterations, 20);  // ... but the cell blocks capture most of the matrix
}

TEST(LinearSolvers, CellBlockPreconditionerIsExactForIsolatedCells) {
  const auto t = make_test_system({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(4, 0, 0), Eigen::Vector3d(0, 4, 0)}, 1, true);
  ASSERT_TRUE(t.system->contacts().empty());
  const Solve k = solve_jacobian_system(t, LinearSolverKind::krylov, 1e-10);
  EXPECT_EQ(k.iterations, 1);
  EXPECT_LT(k.relative_residual, 1e-12);
}

TEST(LinearSolvers, InstantaneousFlowIsTheSameWithEverySolver) {
  const auto t = make_test_system({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2.25, 0, 0)}, 1, true);
  SundialsContext ctx;
  std::vector<std::vector<double>> flows;
  for (auto kind : {LinearSolverKind::klu, LinearSolverKind::umfpack, LinearSolverKind::krylov}) {
    LinearSolverOptions o;
    o.kind = kind;
    flows.push_back(solve_instantaneous_flow(*t.system, 0.0, t.y, ctx, o).ydot);
  }
  double scale = 0;
  for (double v : flows[0]) scale = std::max(scale, std::abs(v));
  for (std::size_t k = 1; k < flows.size(); ++k)
    for (std::size_t i = 0; i < flows[0].size(); ++i) EXPECT_NEAR(flows[k][i], flows[0][i], 1e-9 * scale);
}

TEST(LinearSolvers, NamesParseAndAutoPicksBySize) {
  EXPECT_EQ(parse_linear_solver("umfpack"), LinearSolverKind::umfpack);
  EXPECT_THROW(parse_linear_solver("lu"), std::invalid_argument);
  LinearSolverOptions o;
  EXPECT_EQ(resolve_linear_solver(o, o.auto_threshold - 1), LinearSolverKind::klu);
  EXPECT_EQ(resolve_linear_solver(o, o.auto_threshold), LinearSolverKind::umfpack);
}

// z = M^-1 r for the doublet's Jacobian by RAS; returns |A z - r| / |r|.
double schwarz_defect(const activesurf::testing::TestSystem& t, OverlappingCellBlocks& ras) {
  const MechanicsSystem& sys = *t.system;
  std::vector<double> values(sys.pattern().nnz()), r(sys.size()), z(sys.size()), Az(sys.size(), 0.0);
  sys.matrix(0.0, t.y.data(), t.yp.data(), 1.0, 4.0, values.data());
  for (int i = 0; i < sys.size(); ++i) r[i] = std::sin(0.3 * i + 0.1);
  EXPECT_TRUE(ras.factor(sys.block_pattern(), values.data()));
  ras.solve(r.data(), z.data());
  const SparsePattern& p = sys.pattern();
  double defect = 0, norm = 0;
  for (int i = 0; i < sys.size(); ++i) {
    for (auto k = p.row_ptr[i]; k < p.row_ptr[i + 1]; ++k) Az[i] += values[k] * z[p.cols[k]];
    defect += (Az[i] - r[i]) * (Az[i] - r[i]);
    norm += r[i] * r[i];
  }
  return std::sqrt(defect / norm);
}

TEST(LinearSolvers, OverlappingCellBlocksAreExactWhereTheyCoverTheCoupling) {
  // Apart, each cell's subdomain is its own block, whatever the overlap: exact.
  const auto apart = make_test_system({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(4, 0, 0)}, 1, true);
  ASSERT_TRUE(apart.system->block_pattern()->couplings().empty());
  OverlappingCellBlocks one_layer(1);
  EXPECT_LT(schwarz_defect(apart, one_layer), 1e-12);
  EXPECT_EQ(one_layer.subdomain_size(0), apart.system->cell(0).num_dofs());
  // In contact, subdomains that take in the whole neighbour are the whole doublet: exact.
  const auto doublet = make_test_system({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2.25, 0, 0)}, 1, true);
  OverlappingCellBlocks whole(1, true);
  EXPECT_LT(schwarz_defect(doublet, whole), 1e-10);
  EXPECT_EQ(whole.subdomain_size(0), doublet.system->size());
  // One layer takes in the neighbour's contact face only: grown, not whole, not exact.
  OverlappingCellBlocks layer(1);
  EXPECT_GT(schwarz_defect(doublet, layer), 1e-6);
  EXPECT_GT(layer.subdomain_size(0), doublet.system->cell(0).num_dofs());
  EXPECT_LT(layer.subdomain_size(0), doublet.system->size());
}

TEST(LinearSolvers, OneLayerOfOverlapTakesFewerIterationsThanBlockJacobiOnTheDoublet) {
  const auto t = make_test_system({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2.25, 0, 0)}, 1, true);
  const double tol = 1e-10 * std::sqrt(static_cast<double>(t.system->size()));
  const Solve jacobi = solve_jacobian_system(t, LinearSolverKind::krylov, tol, 0);
  const Solve schwarz = solve_jacobian_system(t, LinearSolverKind::krylov, tol, 1);
  std::printf("iterations: block Jacobi %d, one layer of overlap %d\n", jacobi.iterations, schwarz.iterations);
  EXPECT_LT(schwarz.relative_residual, 1e-9);
  EXPECT_LT(schwarz.iterations, jacobi.iterations);
}

// A contact change keeps the slot's matrix and factorisation (IDA's Newton iteration goes on
// with them) until the next Jacobian, where prepare_jacobian moves both to the new structure:
// the solver must then analyse it anew. Cells coming into contact (couplings appear) and
// moving apart (they vanish), with every solver. Apart, the cell blocks are the exact
// inverse: one Krylov iteration shows the preconditioner was rebuilt for the new structure.
TEST(LinearSolvers, TheSlotKeepsItsFactorsAcrossAContactChangeAndFollowsAtTheNextJacobian) {
  struct Choice {
    LinearSolverKind kind;
    int overlap;
  };
  for (const Choice choice : {Choice{LinearSolverKind::klu, 0}, Choice{LinearSolverKind::umfpack, 0},
                              Choice{LinearSolverKind::krylov, 0}, Choice{LinearSolverKind::krylov, 1}}) {
    SCOPED_TRACE(linear_solver_name(choice.kind) + " overlap " + std::to_string(choice.overlap));
    auto t = make_test_system({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(4, 0, 0)}, 1, true);
    MechanicsSystem& sys = *t.system;
    SundialsContext ctx;
    VectorHandle x(sys.size(), ctx), b(sys.size(), ctx), r(sys.size(), ctx);
    for (int i = 0; i < sys.size(); ++i) b.data()[i] = std::sin(0.3 * i + 0.1);
    LinearSolverOptions options;
    options.kind = choice.kind;
    options.krylov_overlap = choice.overlap;
    LinearSolverSlot slot(options, ctx);
    ASSERT_TRUE(slot.update(sys, x.v));
    const bool direct = choice.kind != LinearSolverKind::krylov;
    const double tol = direct ? 0.0 : 1e-11 * std::sqrt(static_cast<double>(sys.size()));
    const auto relative_residual = [&] {
      SUNMatMatvec(slot.matrix(), x.v, r.v);
      N_VLinearSum(1.0, r.v, -1.0, b.v, r.v);
      return std::sqrt(N_VDotProd(r.v, r.v) / N_VDotProd(b.v, b.v));
    };
    const auto solve = [&] {
      N_VConst(0.0, x.v);
      EXPECT_EQ(SUNLinSolSolve(slot.solver(), slot.matrix(), x.v, b.v, tol), 0);
      return relative_residual();
    };
    const auto new_jacobian_and_solve = [&] {
      slot.prepare_jacobian(sys, slot.matrix());
      EXPECT_EQ(SUNSparseMatrix_NNZ(slot.matrix()), sys.pattern().nnz());
      sys.matrix(0.0, t.y.data(), t.yp.data(), 1.0, 4.0, SUNSparseMatrix_Data(slot.matrix()));
      EXPECT_EQ(SUNLinSolSetup(slot.solver(), slot.matrix()), 0);
      return solve();
    };
    EXPECT_LT(new_jacobian_and_solve(), direct ? 1e-12 : 1e-10);
    // Moved into contact, then apart again: each time the pattern changes.
    for (const double shift : {-1.75, 1.75}) {
      const long nnz_before = sys.pattern().nnz();
      const int version = sys.pattern_version();
      for (int a = 0; a < sys.cell(1).num_vertices(); ++a) t.y[sys.first_dof(1) + 3 * a] += shift;
      sys.update_contacts(t.y.data(), true);
      ASSERT_NE(sys.pattern_version(), version);
      ASSERT_NE(sys.pattern().nnz(), nnz_before);
      EXPECT_FALSE(slot.update(sys, x.v));  // the same cells: matrix and solver kept
      EXPECT_LT(solve(), direct ? 1e-12 : 1e-10) << "the kept factorisation solves the kept matrix";
      EXPECT_LT(new_jacobian_and_solve(), direct ? 1e-12 : 1e-10) << (shift < 0 ? "in contact" : "apart");
      if (!direct && shift > 0) {
        EXPECT_EQ(SUNLinSolNumIters(slot.solver()), 1) << "the preconditioner of the old pattern";
      }
    }
  }
}
