// The adhering doublet of paper Sec. 3.2 on a coarse mesh, with the paper's small friction
// xi~ = 1e-3: two identical cells placed within range without touching form a contact patch,
// never interpenetrate (intersection detector at every output time, and on the final state),
// come to rest mirror-symmetric with equal pressures, and adhere more (larger contact
// fraction, lower pressure) as D~ grows over three values below the buckling threshold,
// within 8 % of the spherical-cap theory's contact fraction (measured +5, -5, -7 %) and
// 0.5 % of its pressure (measured -0.3, -0.2, +0.2 %) (Eqs. 36-39). l~ = 0.1 so that the
// level-2 mesh resolves the potential (the interaction points lie ~0.06 apart).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "geometry/surface_intersections.hpp"
#include "io/trajectory_file.hpp"
#include "simulation/simulation.hpp"

using namespace activesurf;

namespace {

constexpr double kWidth = 0.1, kRmin = 3 * kWidth;

struct DoubletResult {
  double contact_fraction, pressure_change, contact_change, pressure[2], mirror_error;
  Simulation::Outcome::Status status;
  bool final_state_clean;
};

// Closest distance from p to triangle abc (Ericson, Real-Time Collision Detection 5.1.5).
double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  const double denom = 1 / (va + vb + vc);
  return (p - (a + ab * vb * denom + ac * vc * denom)).norm();
}

// Mirror symmetry of the shapes, whatever the parametrisation (vertices may creep along the
// surfaces; the cells may turn about their common axis at the cost of friction only): the
// largest distance from a vertex of the second surface to the first surface reflected
// through the plane that bisects the centre line.
double mirror_distance(const Tessellation& A, const Tessellation& B) {
  auto centre = [](const Tessellation& t) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& v : t.vertices) c += v;
    return Eigen::Vector3d(c / static_cast<double>(t.vertices.size()));
  };
  const Eigen::Vector3d ca = centre(A), cb = centre(B), m = 0.5 * (ca + cb), u = (cb - ca).normalized();
  std::vector<Eigen::Vector3d> mirrored;
  for (const auto& v : A.vertices) mirrored.push_back(v - 2 * (v - m).dot(u) * u);
  double worst = 0;
  for (const auto& p : B.vertices) {
    double best = 1e300;
    for (const auto& t : A.triangles)
      best = std::min(best, point_triangle_distance(p, mirrored[t[0]], mirrored[t[1]], mirrored[t[2]]));
    worst = std::max(worst, best);
  }
  return worst;
}

DoubletResult run_doublet(double d_tilde) {
  const std::string dir = ::testing::TempDir(), tag = std::to_string(d_tilde);
  const std::string yaml = dir + "doublet_" + tag + ".yaml";
  std::ofstream(yaml) << "time: {end: 5.0, output_interval: 1.0}\n"
                      << "integrator: {method: ida, relative_tolerance: 1.0e-4, absolute_tolerance: 1.0e-6}\n"
                      << "adhesion: {depth: " << d_tilde / (kRmin * kWidth) << ", width: " << kWidth
                      << ", r_min: " << kRmin << ", skin: 0.1}\n"
                      << "cells:\n"
                      << "  - {center: [-1.2, 0, 0], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01,"
                      << " viscosity: 1.0, friction: 0.001}\n"
                      << "  - {center: [1.2, 0, 0], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01,"
                      << " viscosity: 1.0, friction: 0.001}\n";
  Scenario s = read_scenario(yaml);
  s.output = dir + "doublet_" + tag + ".h5";
  Simulation sim(s);
  DoubletResult r{};
  r.status = sim.run().status;
  const TrajectoryFrame before = read_trajectory_frame(s.output, -2), last = read_trajectory_frame(s.output, -1);
  const auto& c0 = last.cells[0];
  r.contact_fraction = c0.contact_area / c0.area;
  r.contact_change = std::abs(c0.contact_area / c0.area - before.cells[0].contact_area / before.cells[0].area) /
                     r.contact_fraction;
  r.pressure_change = std::abs(c0.pressure - before.cells[0].pressure) / c0.pressure;
  r.pressure[0] = c0.pressure;
  r.pressure[1] = last.cells[1].pressure;
  // The final state, checked here independently of the run loop's guard.
  const MechanicsSystem& sys = sim.system();
  std::vector<Tessellation> surfaces;
  for (int c = 0; c < 2; ++c) {
    const Eigen::Map<const Eigen::Matrix3Xd> X(last.cells[c].positions.data(), 3, sys.cell(c).num_vertices());
    surfaces.push_back(LimitTessellator(*sys.cell(c).mesh).tessellate(X));
  }
  r.final_state_clean = find_surface_intersections(surfaces).empty();
  r.mirror_error = mirror_distance(surfaces[0], surfaces[1]);
  return r;
}

// Spherical-cap theory (postproc/activesurf/doublet_theory.py): cos theta = 1 - beta D~ / 2.
double cap_contact_fraction(double d_tilde) {
  const double beta = AdhesionPotential(1.0, kWidth, kRmin).beta();
  const double c = 1 - 0.5 * beta * d_tilde, s2 = 1 - c * c;
  return s2 / (2 * s2 + (1 + c) * (1 + c));
}

// The cap theory's pressure 2 gamma / R (gamma = 1): R from the cell's volume 4 pi / 3, a
// sphere of radius R cut by the contact plane at distance R cos theta from its centre.
double cap_pressure(double d_tilde) {
  const double beta = AdhesionPotential(1.0, kWidth, kRmin).beta();
  const double c = 1 - 0.5 * beta * d_tilde;
  const double R = std::cbrt((4.0 / 3.0) / (4.0 / 3.0 - (1 - c) * (1 - c) * (2 + c) / 3.0));
  return 2 / R;
}

}  // namespace

TEST(Doublet, AdheresWithoutInterpenetratingToASymmetricEquilibriumThatGrowsWithAdhesion) {
  std::vector<double> fractions, pressures;
  for (double d_tilde : {0.05, 0.10, 0.15}) {
    const DoubletResult r = run_doublet(d_tilde);
    const double theory = cap_contact_fraction(d_tilde);
    std::printf("D~ = %.2f: contact fraction %.4f (cap theory %.4f), pressure %.5f, last-interval changes %.1e %.1e, "
                "mirror error %.1e\n",
                d_tilde, r.contact_fraction, theory, r.pressure[0], r.contact_change, r.pressure_change, r.mirror_error);
    EXPECT_EQ(r.status, Simulation::Outcome::reached_end) << "D~ = " << d_tilde;  // never intersected
    EXPECT_TRUE(r.final_state_clean);
    EXPECT_GT(r.contact_fraction, 0.5 * theory);                   // a patch formed
    EXPECT_NEAR(r.contact_fraction, theory, 0.08 * theory);         // close to the cap theory
    EXPECT_NEAR(r.pressure[0], cap_pressure(d_tilde), 5e-3 * cap_pressure(d_tilde));
    EXPECT_LT(r.contact_change, 0.01);                              // at rest
    EXPECT_LT(r.pressure_change, 1e-3);
    EXPECT_NEAR(r.pressure[0], r.pressure[1], 1e-9 * r.pressure[0]);  // equal pressures
    // Mirror-symmetric shapes, to a small fraction of the element size h ~ 0.3: measured
    // 2e-6, 3e-5, 1.4e-2. At the largest D~ the coarse mesh (h = 3 l) breaks the symmetry
    // slightly: how the two meshes' interaction points face each other across the patch
    // matters, and it is not mirror-symmetric.
    EXPECT_LT(r.mirror_error, 0.1 * 0.3);
    fractions.push_back(r.contact_fraction);
    pressures.push_back(r.pressure[0]);
  }
  EXPECT_LT(fractions[0], fractions[1]);
  EXPECT_LT(fractions[1], fractions[2]);
  EXPECT_GT(pressures[0], pressures[1]);
  EXPECT_GT(pressures[1], pressures[2]);
}
