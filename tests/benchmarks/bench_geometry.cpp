// Basis-table build time and geometry-evaluation throughput on fitted icospheres.
// Usage: bench_geometry [min_level max_level [quadrature_points]]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "geometry/sphere_fit.hpp"
#include "geometry/surface_integrals.hpp"
#include "mesh/icosphere.hpp"

using namespace activesurf;
using Clock = std::chrono::steady_clock;

static double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

int main(int argc, char** argv) {
  const int lo = argc > 2 ? std::atoi(argv[1]) : 3, hi = argc > 2 ? std::atoi(argv[2]) : 6;
  const int points = argc > 3 ? std::atoi(argv[3]) : 6;
  std::printf("%5s %8s %9s %12s %14s %12s\n", "level", "N_v", "elements", "table [s]",
              "points/s", "area-4pi");
  for (int level = lo; level <= hi; ++level) {
    const ControlMesh ico = make_icosphere(level);
    const Eigen::Matrix3Xd X = fit_sphere(ico.mesh, ico.positions, 1.0);
    auto t0 = Clock::now();
    const BasisTable table(ico.mesh, triangle_rule(points));
    const double t_table = seconds_since(t0);

    // Repeat the full-surface evaluation for at least 0.5 s to get a stable rate.
    int sweeps = 0;
    double area = 0, elapsed = 0;
    t0 = Clock::now();
    do {
      area = measure_surface(table, X).area;
      ++sweeps;
      elapsed = seconds_since(t0);
    } while (elapsed < 0.5);
    const double rate = static_cast<double>(sweeps) * table.num_elements() * table.num_points() / elapsed;
    std::printf("%5d %8d %9d %12.4f %14.3e %12.2e\n", level, ico.mesh.num_vertices(),
                table.num_elements(), t_table, rate, area - 4 * 3.14159265358979323846);
  }
  return 0;
}
