// The remeshing event in a run: a spheroid relaxing to a sphere from a mesh stretched past the
// aspect-ratio threshold gets a new control mesh at the first output (by either method: its
// icosphere refitted, or CGAL's new mesh), goes on as the run on its old mesh does, and a
// restart from a frame after the remesh continues the run exactly. A cell that is not
// star-shaped has her own net relaxed.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "events/cell_population.hpp"
#include "events/remeshing_event.hpp"
#include "geometry/net_relaxation.hpp"
#include "geometry/remesh.hpp"
#include "geometry/sphere_fit.hpp"
#include "geometry/star_refit.hpp"
#include "io/trajectory_file.hpp"
#include "mesh/icosphere.hpp"
#include "simulation/scenario.hpp"
#include "simulation/simulation.hpp"
#include "support/run_checks.hpp"

using namespace activesurf;

namespace {

// An elongated spheroid on a level-2 icosphere (its worst triangle's aspect ratio ~3.5, past
// the threshold 2.5 when remeshing is on) relaxing towards a sphere.
Scenario spheroid(double t_end, bool remesh, const std::string& name, int level = 2,
                  const std::string& method = "icosphere") {
  const std::string path = ::testing::TempDir() + name + ".yaml";
  std::ofstream(path) << "time: {end: " << t_end << ", output_interval: 0.25}\n"
                      << "integrator: {method: ida, relative_tolerance: 1.0e-7, absolute_tolerance: 1.0e-9}\n"
                      << (remesh ? "remeshing: {aspect_ratio: 2.5, method: " + method + "}\n" : "")
                      << "cells:\n  - {semi_axes: [2.6, 0.62, 0.62], level: " << level << ", tension: 1.0, bending_modulus: 0.02,"
                      << " viscosity: 1.0, friction: 0.3}\n";
  Scenario s = read_scenario(path);
  s.output = ::testing::TempDir() + name + ".h5";
  return s;
}

}  // namespace

class RemeshingMethod : public ::testing::TestWithParam<std::string> {};

TEST_P(RemeshingMethod, ASpheroidRemeshedMidRelaxationContinuesLikeTheRunWithoutIt) {
  const std::string method = GetParam();
  Scenario plain = spheroid(0.75, false, "spheroid_plain_" + method);
  Scenario remeshed = spheroid(0.75, true, "spheroid_remeshed_" + method, 2, method);
  Scenario finer = spheroid(0.75, false, "spheroid_level3_" + method, 3);
  Simulation without(plain);
  ASSERT_TRUE(activesurf::testing::ran_to_end(without.run()));
  Simulation with(remeshed);
  ASSERT_TRUE(activesurf::testing::ran_to_end(with.run()));
  ASSERT_TRUE(activesurf::testing::ran_to_end(Simulation(finer).run()));
  EXPECT_TRUE(without.remeshes().empty());
  ASSERT_EQ(with.remeshes().size(), 1u);
  const RemeshRecord& e = with.remeshes().front();
  std::printf("%s\n", e.describe().c_str());
  EXPECT_DOUBLE_EQ(e.time, 0.25);
  ASSERT_EQ(e.cells.size(), 1u);
  EXPECT_EQ(e.cells[0].method, method == "icosphere" ? "icosphere refit" : "CGAL");  // star-shaped, refit well
  EXPECT_GT(e.cells[0].aspect_before, 2.5);
  EXPECT_LE(e.cells[0].aspect_after, 2.5);
  EXPECT_LT(std::abs(e.cells[0].volume_change), 1e-9);  // the volume row's target is unchanged

  // The frame at the event holds the new mesh; the earlier ones the old. A refit keeps the
  // icosphere's triangles and moves its points; CGAL's mesh has other triangles, ~4x as many.
  const TrajectoryFrame before = read_trajectory_frame(remeshed.output, 0), at = read_trajectory_frame(remeshed.output, 1);
  EXPECT_EQ(before.cells[0].positions.size(), 3u * 162);
  EXPECT_EQ(at.cells[0].positions.size(), 3u * e.cells[0].vertices_after);
  if (method == "icosphere") {
    EXPECT_EQ(at.cells[0].triangles, before.cells[0].triangles);
    EXPECT_EQ(e.cells[0].vertices_after, 162);
  } else {
    EXPECT_NE(at.cells[0].triangles, before.cells[0].triangles);
    EXPECT_GT(e.cells[0].vertices_after, 500);
  }
  // Volume after the pressure re-solve: the constraint's, unchanged by the remesh.
  const TrajectoryFrame plain_at = read_trajectory_frame(plain.output, 1);
  EXPECT_NEAR(at.cells[0].volume / plain_at.cells[0].volume, 1.0, 1e-6);

  // The remeshed surface is the old one to the resolution of the level (both round the tips,
  // curvature radius ~0.2 here, a little: the area at the same volume is 0.01 % (refit) or
  // 0.3-0.6 % (CGAL's uniform target edge) smaller; CGAL's net depends on the round-off of its
  // input: states 2e-15 apart, from two builds, gave 706 or 750 vertices and 0.3 or 0.6 %).
  // From there the shape goes on relaxing as without the remesh: at the end
  // the two runs differ by no more than that step plus the discretisation difference between
  // level 2 and level 3 (the remeshed net is ~level 3), and the area falls after the remesh
  // by what it falls without it, to a small fraction. A remesh that spoiled the flow would let
  // the difference grow. (The fall, not the end value, is compared with the fall: CGAL's step
  // alone, up to 1 % of the area, can be a tenth of the fall.)
  const double step = at.cells[0].area - plain_at.cells[0].area;
  const double a2 = read_trajectory_frame(plain.output, -1).cells[0].area;
  const double a3 = read_trajectory_frame(finer.output, -1).cells[0].area;
  const double ar = read_trajectory_frame(remeshed.output, -1).cells[0].area;
  const double fell = plain_at.cells[0].area - a2;
  std::printf("area at t = 0.25: %+.4f by the remesh; at t = 0.75: %.6f level 2, %.6f level 3, %.6f remeshed (fell by "
              "%.4f since t = 0.25)\n", step, a2, a3, ar, fell);
  EXPECT_LT(std::abs(step), (method == "icosphere" ? 1e-3 : 1e-2) * plain_at.cells[0].area);
  EXPECT_GT(fell, 0.5);
  EXPECT_LT(std::abs(ar - a2), std::abs(step) + std::abs(a2 - a3));
  EXPECT_LT(std::abs((at.cells[0].area - ar) - fell), 0.1 * fell);
}

TEST_P(RemeshingMethod, RestartFromAFrameAfterTheRemeshReproducesTheRun) {
  const std::string method = GetParam();
  Scenario full = spheroid(0.75, true, "remesh_full_" + method, 2, method);
  Scenario half = spheroid(0.5, true, "remesh_half_" + method, 2, method);
  Simulation uninterrupted(full);
  ASSERT_TRUE(activesurf::testing::ran_to_end(uninterrupted.run()));
  ASSERT_EQ(uninterrupted.remeshes().size(), 1u);
  ASSERT_LT(uninterrupted.remeshes()[0].time, 0.5);  // the restart frame is after it
  ASSERT_TRUE(activesurf::testing::ran_to_end(Simulation(half).run()));
  Scenario rest = spheroid(0.75, true, "remesh_rest_" + method, 2, method);
  Simulation continued(rest);
  continued.restart_from(half.output, -1);
  ASSERT_TRUE(activesurf::testing::ran_to_end(continued.run()));
  EXPECT_TRUE(continued.remeshes().empty());  // restarted on the remeshed mesh: nothing to do
  const TrajectoryFrame a = read_trajectory_frame(full.output, -1), b = read_trajectory_frame(rest.output, -1);
  ASSERT_EQ(a.cells[0].triangles, b.cells[0].triangles);
  ASSERT_EQ(a.cells[0].positions.size(), b.cells[0].positions.size());
  const auto start = read_trajectory_frame(half.output, -1).cells[0].positions;
  double diff = 0, moved = 0;
  for (std::size_t i = 0; i < a.cells[0].positions.size(); ++i) {
    diff = std::max(diff, std::abs(a.cells[0].positions[i] - b.cells[0].positions[i]));
    moved = std::max(moved, std::abs(a.cells[0].positions[i] - start[i]));
  }
  std::printf("max |full - restarted| = %.2e (moved %.2e since the restart frame)\n", diff, moved);
  EXPECT_GT(moved, 1e-2);
  EXPECT_LT(diff, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Methods, RemeshingMethod, ::testing::Values("icosphere", "cgal"),
                         [](const auto& param_info) { return param_info.param; });

TEST(RemeshingEvent, ThresholdIsLocatedByRootFinding) {
  // A tension gradient drags the material towards one pole and shears the triangles there;
  // the worst aspect ratio passes 2 between two outputs. The remesh must happen where it
  // does, at the root IDA locates, not at the next output.
  const std::string path = ::testing::TempDir() + "remesh_root.yaml";
  std::ofstream(path) << "time: {end: 8.0, output_interval: 2.0}\n"
                      << "integrator: {method: ida, relative_tolerance: 1.0e-6, absolute_tolerance: 1.0e-8}\n"
                      << "remeshing: {aspect_ratio: 2.0}\n"
                      << "cells:\n  - {radius: 1.0, level: 1, tension: 1.0, viscosity: 1.0, friction: 0.5,\n"
                      << "     tension_pattern: [{A: 0, a: 0, value: 3.5449077018110318}, {A: 1, a: 0, value: 1.5}]}\n";
  Scenario s = read_scenario(path);
  s.output = ::testing::TempDir() + "remesh_root.h5";
  Simulation sim(s);
  ASSERT_TRUE(activesurf::testing::ran_to_end(sim.run()));
  ASSERT_EQ(sim.remeshes().size(), 1u);
  const RemeshRecord& e = sim.remeshes().front();
  std::printf("%s\n", e.describe().c_str());
  EXPECT_GT(e.time, 0.0);
  EXPECT_GT(std::abs(e.time / 2.0 - std::round(e.time / 2.0)), 1e-3);  // not an output time
  EXPECT_NEAR(e.cells[0].aspect_before, 2.0, 1e-3);                    // at the crossing
  EXPECT_LT(e.cells[0].aspect_after, 1.5);
  // The frames before the event are on the old mesh, those after on the new one.
  for (int k = 0; k < trajectory_frame_count(s.output); ++k) {
    const TrajectoryFrame f = read_trajectory_frame(s.output, k);
    EXPECT_EQ(f.cells[0].positions.size(), 3u * (f.time < e.time ? 42 : e.cells[0].vertices_after)) << "frame " << k;
  }
}

namespace {

// One cell of `level` (a unit sphere) as a population, its control points then replaced by
// the net of a sphere crowded towards one pole with the cap pushed through to a dent: not
// star-shaped from its centroid (the refit refuses it), so the remeshing event must take the
// other path.
CellPopulation dented_cell(int level) {
  const std::string path = ::testing::TempDir() + "remesh_dented.yaml";
  std::ofstream(path) << "time: {end: 1.0, output_interval: 0.5}\n"
                      << "integrator: {method: ida}\n"
                      << "cells:\n  - {radius: 1.0, level: " << level << ", tension: 1.0, viscosity: 1.0, friction: 0.5}\n";
  const Scenario s = read_scenario(path);
  BuiltSystem built = build_system(s);
  CellPopulation cells(s.cells, std::move(built.system), std::move(built.y0), std::move(built.specs), std::move(built.material));
  const ControlMesh ico = make_icosphere(level);
  Eigen::Matrix3Xd crowded = ico.positions;
  for (Eigen::Index a = 0; a < crowded.cols(); ++a)
    crowded.col(a) = (crowded.col(a).normalized() + Eigen::Vector3d(0, 0, 0.6)).normalized();
  Eigen::Matrix3Xd X = fit_sphere(ico.mesh, crowded, 1.0);
  for (Eigen::Index a = 0; a < X.cols(); ++a)
    if (X(2, a) > 0.5) X(2, a) = 1.0 - X(2, a);
  std::copy(X.data(), X.data() + X.size(), cells.y.begin() + cells.system->first_dof(0));
  return cells;
}

Eigen::Matrix3Xd positions_of(const CellPopulation& cells, int c) {
  return Eigen::Map<const Eigen::Matrix3Xd>(cells.y.data() + cells.system->first_dof(c), 3, cells.system->cell(c).num_vertices());
}

}  // namespace

TEST(RemeshingEvent, ACellThatIsNotStarShapedHasHerOwnNetRelaxedAlongHerSurface) {
  // Measured: level 2: 1.56 -> 1.34, level 3: 1.67 -> 1.34, volume to 1e-15. (The fallback to
  // CGAL's mesh, where the relaxation finds no better net, is met on thin wedges in growth
  // runs; on this shape a second relaxation improves the net again, so it is not reached.)
  for (int level : {2, 3}) {
    CellPopulation cells = dented_cell(level);
    const Eigen::Matrix3Xd X = positions_of(cells, 0);
    const TriangleMesh mesh = *cells.system->cell(0).mesh;
    ASSERT_FALSE(refit_star_shaped(mesh, X, make_icosphere(level)).has_value());
    const double before = worst_aspect_ratio(mesh, X);
    RemeshingEvent event(0.9 * before, true);
    ASSERT_TRUE(event.apply(0.0, cells).has_value()) << "level " << level;
    const RemeshRecord::Cell& r = event.records().at(0).cells.at(0);
    std::printf("level %d: %s\n", level, event.records()[0].describe().c_str());
    EXPECT_EQ(r.method, "relaxed");
    EXPECT_EQ(cells.system->cell(0).mesh->triangles(), mesh.triangles());  // her own connectivity
    const Eigen::Matrix3Xd Y = positions_of(cells, 0);
    EXPECT_DOUBLE_EQ(r.aspect_before, before);
    EXPECT_DOUBLE_EQ(r.aspect_after, worst_aspect_ratio(mesh, Y));
    EXPECT_LE(r.aspect_after, 0.9 * before);
    EXPECT_NEAR(enclosed_volume(mesh, Y) / enclosed_volume(mesh, X), 1.0, 1e-12);
    EXPECT_GT((Y - X).cwiseAbs().maxCoeff(), 1e-2);  // the points did move
    EXPECT_DOUBLE_EQ(cells.remeshed_aspect.at(0), r.aspect_after);
  }
}

TEST(RemeshingEvent, AtALocatedRootJustUnderTheThresholdTheNetIsStillRelaxed) {
  // IDA locates the threshold's crossing to its root tolerance, so the event may see a ratio a
  // hair under the threshold (apply takes ratios above threshold (1 - 1e-6)). The relaxation
  // must still be asked for a better net than the cell's: asked only for the threshold, it
  // returned the net unrelaxed, and the cell went needlessly to CGAL's 4x finer, 4x dearer mesh.
  CellPopulation cells = dented_cell(2);
  const TriangleMesh mesh = *cells.system->cell(0).mesh;
  const double before = worst_aspect_ratio(mesh, positions_of(cells, 0));
  RemeshingEvent event(before * (1 + 5e-7), true);
  ASSERT_TRUE(event.apply(0.0, cells).has_value());
  const RemeshRecord::Cell& r = event.records().at(0).cells.at(0);
  std::printf("%s\n", event.records()[0].describe().c_str());
  EXPECT_EQ(r.method, "relaxed");
  EXPECT_EQ(r.vertices_after, r.vertices_before);
  EXPECT_LT(r.aspect_after, before);
}

TEST(RemeshingEvent, WhereTheRelaxationFindsNoBetterNetTheCellGetsCgalsFinerMesh) {
  // The dented cell's net relaxed again and again until the relaxation finds nothing better
  // (level 2: 1.56, 1.34, 1.29, 1.25, then no better net). Asked for less than that, the
  // event's last resort is CGAL's mesh of her surface: other triangles, ~4x the vertices, the
  // volume kept. It is taken even though its worst ratio is higher across the dent's sharp
  // crease (2.52, measured): on a thin wedge's edge the resolution is what keeps a daughter
  // from folding (growth seed 2 at l~ = 0.1 folded at t = 5 when her even 162-vertex net was
  // kept instead of CGAL's 3.74, 702 vertices; docs/performance.md).
  CellPopulation cells = dented_cell(2);
  const TriangleMesh mesh = *cells.system->cell(0).mesh;
  Eigen::Matrix3Xd X = positions_of(cells, 0);
  bool stuck = false;
  for (int round = 0; round < 10 && !stuck; ++round) {
    Remeshed r = relax_control_net(mesh, X, 0.999 * worst_aspect_ratio(mesh, X));
    stuck = r.sweeps == 0;
    X = std::move(r.control.positions);
  }
  ASSERT_TRUE(stuck) << "the relaxation kept finding better nets";
  std::copy(X.data(), X.data() + X.size(), cells.y.begin() + cells.system->first_dof(0));
  RemeshingEvent event(0.99 * worst_aspect_ratio(mesh, X), true);
  ASSERT_TRUE(event.apply(0.0, cells).has_value());
  const RemeshRecord::Cell& r = event.records().at(0).cells.at(0);
  std::printf("%s\n", event.records()[0].describe().c_str());
  EXPECT_EQ(r.method, "CGAL, as relaxation found no better net");
  const TriangleMesh& fresh = *cells.system->cell(0).mesh;
  EXPECT_NE(fresh.triangles(), mesh.triangles());
  EXPECT_GT(r.vertices_after, 3 * r.vertices_before);
  EXPECT_EQ(static_cast<int>(cells.y.size()), cells.system->size());
  const Eigen::Matrix3Xd Y = positions_of(cells, 0);
  EXPECT_DOUBLE_EQ(r.aspect_after, worst_aspect_ratio(fresh, Y));
  EXPECT_DOUBLE_EQ(cells.remeshed_aspect.at(0), r.aspect_after);
  for (int v = 0; v < fresh.num_vertices(); ++v) EXPECT_GE(fresh.valence(v), 4) << "vertex " << v;
  EXPECT_LT(std::abs(r.volume_change), 1e-9);  // the limit surface's volume
}
