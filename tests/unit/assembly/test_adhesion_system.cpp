// Two adhering cells in the mechanics system: the global Jacobian with its cell-cell blocks
// against finite differences of the residual, and cells out of range feel nothing. A
// flattened cell repelling itself: its self-coupling block and forces the same way.
#include <gtest/gtest.h>

#include <algorithm>

#include "assembly/cell_factory.hpp"
#include "assembly/mechanics_system.hpp"
#include "support/test_meshes.hpp"

using namespace activesurf;

namespace {

struct Doublet {
  std::vector<SphereCell> cells;
  std::unique_ptr<MechanicsSystem> system;
  std::vector<double> y;
};

Doublet doublet(double gap, bool with_adhesion) {
  Doublet d;
  CellParameters p;
  p.kappa = 0.05;
  p.friction = 0.2;
  for (int c = 0; c < 2; ++c) {
    d.cells.push_back(make_sphere_cell(1, 1.0, Eigen::Vector3d((2.0 + gap) * c, 0.0, 0.0), p));
    d.cells.back().positions += 0.02 * activesurf::testing::seeded_random(d.cells.back().positions.cols(), 107 + static_cast<unsigned>(d.cells.size()));
  }
  std::optional<AdhesionModel> adhesion;
  if (with_adhesion)
    adhesion = AdhesionModel{AdhesionTerm(AdhesionPotential(0.5, 0.1, 0.3)), triangle_rule(6), 0.05};
  d.system = std::make_unique<MechanicsSystem>(std::vector<CellModel>{d.cells[0].model, d.cells[1].model}, adhesion);
  for (const auto& c : d.cells) {
    d.y.insert(d.y.end(), c.positions.data(), c.positions.data() + c.positions.size());
    d.y.push_back(1.3);
  }
  d.system->update_contacts(d.y.data(), true);
  return d;
}

// The global Jacobian alpha = 1, beta = cj at (y, a fixed y') as a dense matrix, and the same
// by central differences of the residual.
struct JacobianPair {
  Eigen::MatrixXd exact, fd;
};
JacobianPair jacobian_and_finite_differences(const MechanicsSystem& sys, const std::vector<double>& y) {
  const int n = sys.size();
  std::vector<double> yp(n);
  for (int i = 0; i < n; ++i) yp[i] = 0.1 * std::cos(0.7 * i);
  const double cj = 2.0;
  std::vector<double> values(sys.pattern().nnz());
  sys.matrix(0.0, y.data(), yp.data(), 1.0, cj, values.data());
  JacobianPair out{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd(n, n)};
  const auto& p = sys.pattern();
  for (int r = 0; r < n; ++r)
    for (auto k = p.row_ptr[r]; k < p.row_ptr[r + 1]; ++k) out.exact(r, p.cols[k]) = values[k];
  std::vector<double> Fp(n), Fm(n), Gp(n), Gm(n);
  const double h = 1e-6;
  for (int j = 0; j < n; ++j) {
    auto y1 = y, y2 = y, v1 = yp, v2 = yp;
    y1[j] += h, y2[j] -= h, v1[j] += h, v2[j] -= h;
    sys.residual(0, y1.data(), yp.data(), Fp.data());
    sys.residual(0, y2.data(), yp.data(), Fm.data());
    sys.residual(0, y.data(), v1.data(), Gp.data());
    sys.residual(0, y.data(), v2.data(), Gm.data());
    for (int i = 0; i < n; ++i) out.fd(i, j) = (Fp[i] - Fm[i] + cj * (Gp[i] - Gm[i])) / (2 * h);
  }
  return out;
}

}  // namespace

TEST(AdhesionSystem, JacobianWithCellCellBlocksEqualsFiniteDifferences) {
  Doublet d = doublet(0.25, true);
  const MechanicsSystem& sys = *d.system;
  ASSERT_FALSE(sys.contacts().empty());
  const int n = sys.size();
  const auto [J, fd] = jacobian_and_finite_differences(sys, d.y);
  EXPECT_LT((J - fd).norm(), 1e-6 * J.norm());
  // The off-diagonal cell-cell block is really there.
  const int n0 = 3 * sys.cell(0).num_vertices() + 1;
  EXPECT_GT(J.block(0, n0, n0, n - n0).norm(), 1e-3 * J.norm());
  EXPECT_LT((J.block(0, n0, n0, n - n0) - fd.block(0, n0, n0, n - n0)).norm(), 1e-6 * J.norm());
}

// IDA's distributed setup assembles dF/dy (alpha = 1, beta = 0) and dF/dydot (alpha = 0,
// beta = 1) apart and adds them with c_j; the velocity matrix skips the position-only terms
// (energies, adhesion), so the parts must still add up to the full matrix checked above.
TEST(AdhesionSystem, PositionAndVelocityPartsAddUpToTheFullMatrix) {
  Doublet d = doublet(0.25, true);
  const MechanicsSystem& sys = *d.system;
  ASSERT_FALSE(sys.contacts().empty());
  const int n = sys.size();
  std::vector<double> yp(n);
  for (int i = 0; i < n; ++i) yp[i] = 0.1 * std::cos(0.7 * i);
  const double cj = 2.0;
  const std::size_t nnz = static_cast<std::size_t>(sys.pattern().nnz());
  std::vector<double> full(nnz), dy(nnz), dydot(nnz);
  sys.matrix(0.0, d.y.data(), yp.data(), 1.0, cj, full.data());
  sys.matrix(0.0, d.y.data(), yp.data(), 1.0, 0.0, dy.data());
  sys.matrix(0.0, d.y.data(), yp.data(), 0.0, 1.0, dydot.data());
  // The pressure column dF/dP multiplies neither X nor Xdot: each part has it whole.
  const std::vector<int>& pressures = sys.layout().pressure_dofs;
  const SparsePattern& p = sys.pattern();
  double diff = 0, scale = 0, dFdP = 0;
  for (int i = 0; i < n; ++i)
    for (auto e = p.row_ptr[i]; e < p.row_ptr[i + 1]; ++e) {
      scale = std::max(scale, std::abs(full[e]));
      if (std::find(pressures.begin(), pressures.end(), static_cast<int>(p.cols[e])) != pressures.end()) {
        diff = std::max({diff, std::abs(dy[e] - full[e]), std::abs(dydot[e] - full[e])});
        dFdP = std::max(dFdP, std::abs(full[e]));
      } else {
        diff = std::max(diff, std::abs(dy[e] + cj * dydot[e] - full[e]));
      }
    }
  EXPECT_GT(dFdP, 0);
  EXPECT_LT(diff, 1e-12 * scale);
}

TEST(AdhesionSystem, CellsOutOfRangeFeelNothing) {
  Doublet with = doublet(1.0, true), without = doublet(1.0, false);
  ASSERT_TRUE(with.system->contacts().empty());
  const int n = with.system->size();
  std::vector<double> yp(n, 0.01), Fa(n), Fb(n);
  with.system->residual(0, with.y.data(), yp.data(), Fa.data());
  without.system->residual(0, with.y.data(), yp.data(), Fb.data());
  EXPECT_EQ(Fa, Fb);
  EXPECT_EQ(with.system->pattern().nnz(), without.system->pattern().nnz());
}

TEST(AdhesionSystem, AdhesionForcesAreMinusTheGradientOfTheInteractionEnergyAndSumToZero) {
  Doublet d = doublet(0.25, true);
  const MechanicsSystem& sys = *d.system;
  const int n = sys.size();
  std::vector<double> F(n, 0.0);
  sys.add_adhesion(d.y.data(), F.data(), 0, nullptr);
  const double h = 1e-6;
  double err = 0, norm = 0;
  for (int i = 0; i < n; ++i) {
    if (i == sys.pressure_dof(0) || i == sys.pressure_dof(1)) continue;
    std::vector<double> yp = d.y, ym = d.y;
    yp[i] += h;
    ym[i] -= h;
    const double fd = (sys.adhesion_energy(yp.data()) - sys.adhesion_energy(ym.data())) / (2 * h);
    err = std::max(err, std::abs(fd - F[i]));
    norm = std::max(norm, std::abs(F[i]));
  }
  ASSERT_GT(norm, 0);
  EXPECT_LT(err, 1e-6 * norm);
  // Newton's third law: the pair energy depends on differences only, so the adhesion forces
  // on all vertices of both cells sum to zero.
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (int c = 0; c < 2; ++c)
    for (int a = 0; a < sys.cell(c).num_vertices(); ++a) total += Eigen::Map<const Eigen::Vector3d>(&F[sys.first_dof(c) + 3 * a]);
  EXPECT_LT(total.norm(), 1e-12 * norm * n);
}

namespace {

// One cell flattened to a pancake 0.2 thick, its faces within r_min = 0.3 of each other.
struct Pancake {
  std::unique_ptr<MechanicsSystem> system;
  std::vector<double> y;
};

Pancake pancake(bool self_repulsion) {
  Pancake d;
  CellParameters p;
  p.kappa = 0.05;
  p.friction = 0.2;
  SphereCell cell = make_sphere_cell(2, 1.0, Eigen::Vector3d::Zero(), p);
  Eigen::Matrix3Xd X = Eigen::Vector3d(1, 1, 0.1).asDiagonal() * cell.positions;
  X += 0.01 * activesurf::testing::seeded_random(X.cols(), 211);
  AdhesionModel adhesion{AdhesionTerm(AdhesionPotential(0.5, 0.1, 0.3)), triangle_rule(6), 0.05};
  if (self_repulsion) adhesion.self_repulsion = AdhesionTerm(adhesion.term.potential().repulsive_part());
  d.system = std::make_unique<MechanicsSystem>(std::vector<CellModel>{cell.model}, adhesion);
  d.y.assign(X.data(), X.data() + X.size());
  d.y.push_back(1.3);
  d.system->update_contacts(d.y.data(), true);
  return d;
}

}  // namespace

TEST(SelfRepulsion, JacobianWithTheSelfCouplingBlockEqualsFiniteDifferences) {
  Pancake d = pancake(true);
  const MechanicsSystem& sys = *d.system;
  ASSERT_FALSE(sys.contacts().empty());
  for (const auto& p : sys.contacts()) ASSERT_EQ(p.cell_i, p.cell_j);
  const int n = sys.size();
  const auto [J, fd] = jacobian_and_finite_differences(sys, d.y);
  EXPECT_LT((J - fd).norm(), 1e-6 * J.norm());
  // The self-coupling block is there: the same cell without self-repulsion has a smaller
  // pattern, and the entries it lacks carry a real part of the Jacobian.
  Pancake plain = pancake(false);
  ASSERT_LT(plain.system->pattern().nnz(), sys.pattern().nnz());
  const auto& q = plain.system->pattern();
  Eigen::MatrixXd outside = J;
  for (int r = 0; r < n; ++r)
    for (auto k = q.row_ptr[r]; k < q.row_ptr[r + 1]; ++k) outside(r, q.cols[k]) = 0;
  EXPECT_GT(outside.norm(), 1e-4 * J.norm());
  EXPECT_LT((outside - (fd - fd.cwiseProduct((outside.array() == 0).cast<double>().matrix()))).norm(), 1e-6 * J.norm());
}

TEST(SelfRepulsion, ForcesAreMinusTheEnergyGradientPushTheFacesApartAndSumToZero) {
  Pancake d = pancake(true);
  const MechanicsSystem& sys = *d.system;
  const int n = sys.size();
  std::vector<double> F(n, 0.0);
  sys.add_adhesion(d.y.data(), F.data(), 0, nullptr);
  ASSERT_GT(sys.self_repulsion_energy(d.y.data()), 0);
  EXPECT_EQ(sys.adhesion_energy(d.y.data()), 0);  // a cell alone has no adhesion
  const double h = 1e-6;
  double err = 0, norm = 0;
  for (int i = 0; i + 1 < n; ++i) {
    std::vector<double> yp = d.y, ym = d.y;
    yp[i] += h;
    ym[i] -= h;
    const double fd = (sys.self_repulsion_energy(yp.data()) - sys.self_repulsion_energy(ym.data())) / (2 * h);
    err = std::max(err, std::abs(fd - F[i]));
    norm = std::max(norm, std::abs(F[i]));
  }
  ASSERT_GT(norm, 0);
  EXPECT_LT(err, 1e-6 * norm);
  // The force -F pushes the upper face up and the lower one down; in all, nothing.
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  double up = 0;
  for (int a = 0; a < sys.cell(0).num_vertices(); ++a) {
    const Eigen::Vector3d f = -Eigen::Map<const Eigen::Vector3d>(&F[3 * a]);
    total += f;
    up += d.y[3 * a + 2] > 0 ? f.z() : -f.z();
  }
  EXPECT_GT(up, 0.1 * norm);
  EXPECT_LT(total.norm(), 1e-12 * norm * n);
}
