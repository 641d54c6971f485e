// Reparametrisation (paper Sec. 2.3): the mesh energy gradient is exact, the relaxation
// improves mesh quality while leaving the shape, volume and area unchanged within stated
// tolerances, and a material field is carried along.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "events/mesh_energy.hpp"
#include "events/reparametrisation.hpp"
#include "geometry/sphere_fit.hpp"
#include "geometry/surface_integrals.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/mesh_quality.hpp"
#include "subdivision/box_spline.hpp"
#include "support/test_meshes.hpp"

using namespace activesurf;

namespace {

// Rotation about z by an angle growing with z: a tangential distortion of a sphere.
Eigen::Vector3d twist(const Eigen::Vector3d& x, double k) {
  return Eigen::AngleAxisd(k * x.z(), Eigen::Vector3d::UnitZ()) * x;
}

// Largest distance from the points of surface B to surface A, measured along A's normal at
// the nearest of A's sample points (brute force; both are fine samples of smooth surfaces).
double max_normal_distance(const BasisTable& table, const Eigen::Matrix3Xd& A, const Eigen::Matrix3Xd& B) {
  std::vector<SurfacePoint> a;
  for_each_surface_point(table, A, [&](int, int, const SurfacePoint& p, double) { a.push_back(p); });
  double worst = 0;
  for_each_surface_point(table, B, [&](int, int, const SurfacePoint& p, double) {
    const SurfacePoint* best = &a[0];
    for (const auto& s : a)
      if ((s.x - p.x).squaredNorm() < (best->x - p.x).squaredNorm()) best = &s;
    worst = std::max(worst, std::abs((p.x - best->x).dot(best->n)));
  });
  return worst;
}

}  // namespace

TEST(MeshEnergy, GradientMatchesFiniteDifferences) {
  const ControlMesh ico = make_icosphere(1);
  Eigen::Matrix3Xd X = ico.positions + 0.05 * activesurf::testing::seeded_random(ico.positions.cols(), 106);
  const double mean = mean_triangle_area(ico.mesh, X);
  const MeshEnergy f = mesh_energy(ico.mesh, X, 1.3, 0.7, mean);
  const double h = 1e-6;
  double worst = 0;
  for (int a = 0; a < X.cols(); ++a)
    for (int k = 0; k < 3; ++k) {
      Eigen::Matrix3Xd P = X, M = X;
      P(k, a) += h;
      M(k, a) -= h;
      const double fd = (mesh_energy(ico.mesh, P, 1.3, 0.7, mean).value - mesh_energy(ico.mesh, M, 1.3, 0.7, mean).value) / (2 * h);
      worst = std::max(worst, std::abs(fd - f.gradient(k, a)));
    }
  EXPECT_LT(worst, 1e-6 * f.gradient.norm());
}

TEST(Reparametrisation, ImprovesTheMeshAndKeepsTheShape) {
  const ControlMesh ico = make_icosphere(2);
  const BasisTable table(ico.mesh, triangle_rule(6));
  const Eigen::Matrix3Xd X0 = fit_sphere(ico.mesh, ico.positions, 1.0);
  Eigen::Matrix3Xd X(3, X0.cols());
  for (int a = 0; a < X0.cols(); ++a) X.col(a) = twist(X0.col(a), 1.2);
  const Eigen::Matrix3Xd before = X;
  Eigen::Matrix3Xd material = X0;  // material coordinates carried by the control points

  const auto m0 = measure_surface(table, X);
  const ReparametrisationReport r = reparametrise(ico.mesh, table, X, ReparametrisationOptions{}, &material);
  const auto m1 = measure_surface(table, X);
  const double moved = (X - before).colwise().norm().maxCoeff();
  const double shape = max_normal_distance(table, before, X);
  std::printf("iterations %d, mesh energy %.4f -> %.4f, max I %.3f -> %.3f, vertices moved up to %.3f\n",
              r.iterations, r.energy_before, r.energy_after, r.max_I_before, r.max_I_after, moved);
  std::printf("volume change %.2e, area change %.2e, max normal displacement %.2e\n",
              std::abs(m1.volume / m0.volume - 1), std::abs(m1.area / m0.area - 1), shape);
  EXPECT_LT(r.energy_after, r.energy_before);
  EXPECT_LT(r.max_I_after, r.max_I_before - 0.5);
  EXPECT_GT(moved, 0.04);  // it really moved the mesh (mean edge length 0.3)
  // Stated tolerances (mesh of 162 vertices, h = 0.3): volume and area within 1e-3, the
  // limit surface within 5e-3 R of where it was.
  EXPECT_LT(std::abs(m1.volume / m0.volume - 1), 1e-3);
  EXPECT_LT(std::abs(m1.area / m0.area - 1), 1e-3);
  EXPECT_LT(shape, 5e-3);

  // The material field still labels the material points: at a surface point, the carried
  // material coordinate is the untwisted position, up to the interpolation error the field
  // had before (the twist is not in the spline space); without advection it would not be.
  auto material_error = [&](const Eigen::Matrix3Xd& positions, const Eigen::Matrix3Xd& field) {
    double err = 0;
    for_each_surface_point(table, positions, [&](int e, int q, const SurfacePoint& p, double) {
      const auto sm = table.shape_matrix(e, q);
      const auto c = table.controls(e);
      Eigen::Vector3d m = Eigen::Vector3d::Zero();
      for (std::size_t a = 0; a < c.size(); ++a) m += sm(kValue, static_cast<Eigen::Index>(a)) * field.col(c[a]);
      err = std::max(err, (m - twist(p.x, -1.2)).norm());
    });
    return err;
  };
  const double baseline = material_error(before, X0), advected = material_error(X, material),
               frozen = material_error(X, X0);
  std::printf("material field error: before %.2e, advected %.2e, not advected %.2e\n", baseline, advected, frozen);
  EXPECT_LT(advected, 1.5 * baseline);
  EXPECT_GT(frozen, 3 * baseline);
}
