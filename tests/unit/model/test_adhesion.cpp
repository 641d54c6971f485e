// The adhesion potential (Eqs. 25-27), the contact constant beta (Eq. 38), the flat-plate
// limit 2 pi zeta(d), and the pair term's exact derivatives, symmetry and invariance.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "geometry/sphere_fit.hpp"
#include "mesh/icosphere.hpp"
#include "model/adhesion_term.hpp"
#include "subdivision/quadrature.hpp"
#include "support/test_meshes.hpp"

using namespace activesurf;

TEST(AdhesionPotential, MorseWithC2CutoffAndTheContactConstantBeta) {
  const double D = 0.7, l = 0.02, rmin = 3 * l;
  const AdhesionPotential phi(D, l, rmin);
  EXPECT_NEAR(phi(rmin).phi, -D, 1e-14);
  EXPECT_NEAR(phi(rmin).dphi, 0, 1e-12);
  EXPECT_EQ(phi(rmin + 3 * l).phi, 0.0);
  EXPECT_EQ(phi(1.0).phi, 0.0);
  // Derivatives against finite differences, including around the joints r_min and r_cut.
  for (double r : {0.8 * rmin, rmin - 1e-4, rmin + 1e-4, 1.5 * rmin, rmin + 3 * l - 1e-4}) {
    const double h = 1e-7;
    EXPECT_NEAR(phi(r).dphi, (phi(r + h).phi - phi(r - h).phi) / (2 * h), 1e-5 * D / l) << r;
    EXPECT_NEAR(phi(r).d2phi, (phi(r + h).dphi - phi(r - h).dphi) / (2 * h), 1e-4 * D / (l * l)) << r;
  }
  // C2 across the joints: value, slope and curvature continuous.
  for (double r0 : {rmin, rmin + 3 * l}) {
    const auto a = phi(r0 - 1e-9), b = phi(r0 + 1e-9);
    EXPECT_NEAR(a.phi, b.phi, 1e-8 * D);
    EXPECT_NEAR(a.dphi, b.dphi, 1e-6 * D / l);
    EXPECT_NEAR(a.d2phi, b.d2phi, 1e-4 * D / (l * l));
  }
  // Paper Sec. 3.2: beta(r_min / l = 3) ~ 10.7, buckling threshold 2 / beta ~ 0.187; beta
  // depends on r_min / l only.
  EXPECT_NEAR(phi.beta(), 10.7, 0.05);
  EXPECT_NEAR(AdhesionPotential(3.0, 0.05, 0.15).beta(), phi.beta(), 1e-9);
  EXPECT_NEAR(2 / phi.beta(), 0.187, 0.001);
}

TEST(AdhesionPotential, FlatPlatesInteractWithTwoPiZetaPerUnitArea) {
  // The energy per unit area of a plate at height d over an infinite plate: the integral of
  // phi(sqrt(rho^2 + d^2)) over the lower plane, by the triangle rules on a fine grid.
  const AdhesionPotential phi(1.0, 0.02, 0.06);
  const QuadratureRule rule = triangle_rule(12);
  const double L = 0.2;  // half-size of the lower plate, beyond the cut-off
  for (double d : {0.045, 0.06, 0.08}) {
    std::vector<double> err;
    for (int n : {20, 40, 80}) {
      const double h = 2 * L / n;
      double sum = 0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          for (int half = 0; half < 2; ++half)
            for (int q = 0; q < rule.size(); ++q) {
              const Eigen::Vector2d s = rule.points[q];
              // Two triangles per square: (0,0),(1,0),(0,1) and (1,1),(0,1),(1,0).
              const Eigen::Vector2d uv = half == 0 ? s : Eigen::Vector2d(1 - s[0], 1 - s[1]);
              const double x = -L + h * (i + uv[0]), y = -L + h * (j + uv[1]);
              sum += 0.5 * rule.weights[q] * h * h * phi(std::sqrt(x * x + y * y + d * d)).phi;
            }
      err.push_back(std::abs(sum - 2 * std::numbers::pi * phi.zeta(d)) / std::abs(2 * std::numbers::pi * phi.zeta(d)));
    }
    std::printf("d = %.3f: relative errors %.2e %.2e %.2e\n", d, err[0], err[1], err[2]);
    EXPECT_LT(err[2], 1e-6);
    EXPECT_LT(err[2], err[0]);
  }
}

namespace {

// AdhesionPotential::evaluate against the scalar operator() at every r.
void expect_vectorised_equals_scalar(const AdhesionPotential& phi, const std::vector<double>& r) {
  std::vector<double> f(r.size()), f1(r.size()), f2(r.size());
  phi.evaluate(r.data(), static_cast<int>(r.size()), f.data(), f1.data(), f2.data());
  for (std::size_t i = 0; i < r.size(); ++i) {
    const auto v = phi(r[i]);
    EXPECT_NEAR(f[i], v.phi, 1e-13 * (1 + std::abs(v.phi))) << r[i];
    EXPECT_NEAR(f1[i], v.dphi, 1e-13 * (1 + std::abs(v.dphi))) << r[i];
    EXPECT_NEAR(f2[i], v.d2phi, 1e-12 * (1 + std::abs(v.d2phi))) << r[i];
  }
}

}  // namespace

TEST(AdhesionPotential, VectorisedEvaluationEqualsTheScalarOne) {
  const AdhesionPotential phi(0.8, 0.1, 0.3);
  std::vector<double> r;
  for (double x = 0.05; x < phi.cutoff(); x += 0.0137) r.push_back(x);  // core, well, step, all chunks
  ASSERT_GT(r.size() % AdhesionPotential::chunk, 0u);                  // and a ragged tail
  expect_vectorised_equals_scalar(phi, r);
}

TEST(AdhesionPotential, RepulsivePartIsTheMorseCoreShiftedToZeroAtRminAndNothingBeyond) {
  const double D = 0.8, l = 0.1, rmin = 0.3;
  const AdhesionPotential full(D, l, rmin), rep = full.repulsive_part();
  EXPECT_DOUBLE_EQ(rep.cutoff(), rmin);
  for (double r : {0.05, 0.17, 0.25, rmin - 1e-3}) {
    const double E = std::exp((rmin - r) / l);
    EXPECT_NEAR(rep(r).phi, D * (1 - E) * (1 - E), 1e-13 * D * E * E) << r;
    EXPECT_NEAR(rep(r).phi, full(r).phi + D, 1e-13 * D * E * E) << r;  // the same forces as the full one
    EXPECT_GT(rep(r).phi, 0) << r;
    EXPECT_LT(rep(r).dphi, 0) << r;  // repulsive
    const double h = 1e-7;
    EXPECT_NEAR(rep(r).dphi, (rep(r + h).phi - rep(r - h).phi) / (2 * h), 1e-6 * D / l * E * E) << r;
    EXPECT_NEAR(rep(r).d2phi, (rep(r + h).dphi - rep(r - h).dphi) / (2 * h), 1e-5 * D / (l * l) * E * E) << r;
  }
  for (double r : {rmin, rmin + 1e-3, 0.5}) EXPECT_EQ(rep(r).phi, 0.0) << r;
  // C1 at r_min: value and slope vanish from below.
  EXPECT_NEAR(rep(rmin - 1e-9).phi, 0, 1e-15);
  EXPECT_NEAR(rep(rmin - 1e-9).dphi, 0, 1e-7 * D / l);
  // The vectorised evaluation takes the same branch (chunks straddling r_min).
  std::vector<double> r;
  for (double x = 0.05; x < 0.45; x += 0.0137) r.push_back(x);
  expect_vectorised_equals_scalar(rep, r);
}

namespace {

struct TwoCells {
  ControlMesh ico = make_icosphere(1);
  BasisTable table{ico.mesh, triangle_rule(6)};
  Eigen::Matrix3Xd XI, XJ;
  AdhesionTerm term{AdhesionPotential(0.8, 0.1, 0.3)};
  int e = -1, f = -1;
  TwoCells() {
    XI = fit_sphere(ico.mesh, ico.positions, 1.0) + 0.03 * activesurf::testing::seeded_random(ico.positions.cols(), 102);
    XJ = fit_sphere(ico.mesh, ico.positions, 1.0, Eigen::Vector3d(2.3, 0.05, -0.02));
    XJ += 0.03 * activesurf::testing::seeded_random(ico.positions.cols(), 103);
    // The interacting pair with the largest energy.
    double best = 0;
    for (int a = 0; a < table.num_elements(); ++a)
      for (int b = 0; b < table.num_elements(); ++b) {
        const double v = std::abs(term.pair_value(table, a, XI, table, b, XJ));
        if (v > best) best = v, e = a, f = b;
      }
  }
};

}  // namespace

TEST(AdhesionTerm, PairGradientAndHessianBlocksMatchFiniteDifferences) {
  TwoCells s;
  ASSERT_GE(s.e, 0);
  const PairDerivatives d = s.term.pair_derivatives(s.table, s.e, s.XI, s.table, s.f, s.XJ, true);
  EXPECT_NEAR(d.value, s.term.pair_value(s.table, s.e, s.XI, s.table, s.f, s.XJ), 1e-14 * std::abs(d.value));
  const auto cI = s.table.controls(s.e), cJ = s.table.controls(s.f);
  const int nI = 3 * static_cast<int>(cI.size()), nJ = 3 * static_cast<int>(cJ.size());
  const double h = 1e-6;
  Eigen::VectorXd fgI(nI), fgJ(nJ);
  Eigen::MatrixXd fII(nI, nI), fJI(nJ, nI), fJJ(nJ, nJ);
  for (int i = 0; i < nI + nJ; ++i) {
    Eigen::Matrix3Xd Ip = s.XI, Im = s.XI, Jp = s.XJ, Jm = s.XJ;
    if (i < nI) Ip(i % 3, cI[i / 3]) += h, Im(i % 3, cI[i / 3]) -= h;
    else Jp((i - nI) % 3, cJ[(i - nI) / 3]) += h, Jm((i - nI) % 3, cJ[(i - nI) / 3]) -= h;
    const double fd = (s.term.pair_value(s.table, s.e, Ip, s.table, s.f, Jp) - s.term.pair_value(s.table, s.e, Im, s.table, s.f, Jm)) / (2 * h);
    const auto dp = s.term.pair_derivatives(s.table, s.e, Ip, s.table, s.f, Jp, false);
    const auto dm = s.term.pair_derivatives(s.table, s.e, Im, s.table, s.f, Jm, false);
    if (i < nI) {
      fgI[i] = fd;
      fII.col(i) = (dp.grad_I - dm.grad_I) / (2 * h);
      fJI.col(i) = (dp.grad_J - dm.grad_J) / (2 * h);
    } else {
      fgJ[i - nI] = fd;
      fJJ.col(i - nI) = (dp.grad_J - dm.grad_J) / (2 * h);
    }
  }
  EXPECT_LT((fgI - d.grad_I).norm(), 1e-6 * d.grad_I.norm());
  EXPECT_LT((fgJ - d.grad_J).norm(), 1e-6 * d.grad_J.norm());
  EXPECT_LT((fII - d.H_II).norm(), 1e-6 * d.H_II.norm());
  EXPECT_LT((fJJ - d.H_JJ).norm(), 1e-6 * d.H_JJ.norm());
  EXPECT_LT((fJI - d.H_IJ.transpose()).norm(), 1e-6 * d.H_IJ.norm());  // the off-diagonal cell-cell block
}

TEST(AdhesionTerm, PairEnergyIsSymmetricAndInvariantUnderRigidMotionsAndZeroOutOfRange) {
  TwoCells s;
  const double v = s.term.pair_value(s.table, s.e, s.XI, s.table, s.f, s.XJ);
  EXPECT_NEAR(s.term.pair_value(s.table, s.f, s.XJ, s.table, s.e, s.XI), v, 1e-15 * std::abs(v));
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.9, Eigen::Vector3d(0.3, -1, 0.5).normalized()).toRotationMatrix();
  const Eigen::Vector3d b(1, 2, 3);
  const Eigen::Matrix3Xd RI = (R * s.XI).colwise() + b, RJ = (R * s.XJ).colwise() + b;
  EXPECT_NEAR(s.term.pair_value(s.table, s.e, RI, s.table, s.f, RJ), v, 1e-12 * std::abs(v));
  // Beyond the cut-off the pair contributes exactly nothing.
  const Eigen::Matrix3Xd far = s.XJ.colwise() + Eigen::Vector3d(0.5, 0, 0);
  double total = 0;
  for (int a = 0; a < s.table.num_elements(); ++a)
    for (int c = 0; c < s.table.num_elements(); ++c) total += std::abs(s.term.pair_value(s.table, a, s.XI, s.table, c, far));
  EXPECT_EQ(total, 0.0);
}
