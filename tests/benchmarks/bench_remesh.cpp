// Cost of the two remeshing methods of the run loop on a sphere and an elongated spheroid:
// CGAL's new mesh (remesh_limit_surface at the target the run loop uses: half the edge of the
// level's icosphere over the cell's area) and the refit of the cell's own icosphere
// (refit_star_shaped), with the quality and size of the result, and on the sphere how far the
// new limit surface lies from the old one (the old is the fitted unit sphere to ~1e-4 at
// level 2, ~1e-5 at level 3: the distance to the exact sphere bounds both).
// Usage: bench_remesh [min_level max_level]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <tuple>

#include "bench_timing.hpp"
#include "geometry/limit_tessellation.hpp"
#include "geometry/remesh.hpp"
#include "geometry/sphere_fit.hpp"
#include "geometry/star_refit.hpp"
#include "geometry/surface_integrals.hpp"
#include "mesh/icosphere.hpp"

using namespace activesurf;

int main(int argc, char** argv) {
  const int lo = argc > 2 ? std::atoi(argv[1]) : 2, hi = argc > 2 ? std::atoi(argv[2]) : 3;
  std::printf("%5s %-22s %-9s %8s %10s %10s %12s %10s %14s\n", "level", "shape", "method", "N_v", "N_v after", "aspect",
              "remesh [s]", "scale - 1", "|r - 1| max");
  for (int level = lo; level <= hi; ++level) {
    const ControlMesh ico = make_icosphere(level);
    const Eigen::Matrix3Xd sphere = fit_sphere(ico.mesh, ico.positions, 1.0);
    const struct {
      const char* name;
      Eigen::Vector3d axes;
    } shapes[] = {{"sphere", {1, 1, 1}}, {"spheroid 2.6x0.62x0.62", {2.6, 0.62, 0.62}}};
    for (const auto& shape : shapes) {
      const Eigen::Matrix3Xd X = shape.axes.asDiagonal() * sphere;
      const double area = measure_surface(BasisTable(ico.mesh, triangle_rule(6)), X).area;
      const double target = 0.5 * std::sqrt(4.0 * area / (std::sqrt(3.0) * 20.0 * std::pow(4.0, level)));
      const double seconds = bench::time_per_call([&] { remesh_limit_surface(ico.mesh, X, target); }, 2.0);
      const double refit_seconds = bench::time_per_call([&] { refit_star_shaped(ico.mesh, X, ico); }, 2.0);
      const Remeshed cgal = remesh_limit_surface(ico.mesh, X, target);
      const Remeshed refit = refit_star_shaped(ico.mesh, X, ico).value();
      for (const auto& [method, r, t] : {std::tuple{"CGAL", &cgal, seconds}, std::tuple{"refit", &refit, refit_seconds}}) {
        double off_sphere = 0;
        for (const auto& x : LimitTessellator(r->control.mesh).tessellate(r->control.positions).vertices)
          off_sphere = std::max(off_sphere, std::abs(x.norm() - 1));
        char distance[32] = "-";
        if (shape.axes == Eigen::Vector3d::Ones()) std::snprintf(distance, sizeof distance, "%.2e", off_sphere);
        std::printf("%5d %-22s %-9s %8d %10d %10.2f %12.3f %10.2e %14s\n", level, shape.name, method,
                    ico.mesh.num_vertices(), r->control.mesh.num_vertices(),
                    worst_aspect_ratio(r->control.mesh, r->control.positions), t, r->volume_scale - 1, distance);
      }
    }
  }
  return 0;
}
