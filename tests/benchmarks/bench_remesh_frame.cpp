// The remeshing event's nets for the cells of one frame of a run, and optionally a division's
// daughters of one of them: the worst control-triangle aspect ratio (1 = equilateral) of each
// cell's net as written, of her icosphere refitted along rays from her centroid (refit_star_shaped;
// "-" where she is not star-shaped), of that refit relaxed along the surface
// (relax_control_net; the event's rule), and of her own net relaxed (the best of four rounds of
// 5 sweeps, or the net as written where none is better); the relaxation's time.
// Usage: bench_remesh_frame RUN.h5 FRAME LEVEL [CELL NX NY NZ SEPARATION]
//   with CELL..: that cell divided by the plane through her centroid with normal (NX, NY, NZ),
//   the daughters SEPARATION apart (the division's d*), and their nets' aspect ratios.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "bench_timing.hpp"
#include "events/division.hpp"
#include "geometry/limit_tessellation.hpp"
#include "geometry/net_relaxation.hpp"
#include "geometry/star_refit.hpp"
#include "io/trajectory_file.hpp"
#include "mesh/icosphere.hpp"

using namespace activesurf;

namespace {

ControlMesh net_of(const CellFrame& c) {
  const int n = static_cast<int>(c.positions.size() / 3);
  return {TriangleMesh(n, triangles_from_flat(c.triangles, n)), Eigen::Map<const Eigen::Matrix3Xd>(c.positions.data(), 3, n)};
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc != 4 && argc != 9) {
    std::fprintf(stderr, "usage: bench_remesh_frame RUN.h5 FRAME LEVEL [CELL NX NY NZ SEPARATION]\n");
    return 2;
  }
  const TrajectoryFrame frame = read_trajectory_frame(argv[1], std::atoi(argv[2]));
  const ControlMesh ico = make_icosphere(std::atoi(argv[3]));
  std::printf("t = %.4f\n%6s %8s %8s %10s %10s %12s\n", frame.time, "cell", "written", "refit", "relaxed", "own relaxed",
              "relax [s]");
  for (const CellFrame& c : frame.cells) {
    const ControlMesh net = net_of(c);
    const auto refit = refit_star_shaped(net.mesh, net.positions, ico);
    char refit_text[16] = "-", relaxed_text[16] = "-";
    if (refit) {
      std::snprintf(refit_text, sizeof refit_text, "%.2f", worst_aspect_ratio(ico.mesh, refit->control.positions));
      const Remeshed r = relax_control_net(ico.mesh, refit->control.positions);
      std::snprintf(relaxed_text, sizeof relaxed_text, "%.2f", worst_aspect_ratio(ico.mesh, r.control.positions));
    }
    const Remeshed own = relax_control_net(net.mesh, net.positions, 0);  // all 20 sweeps
    const double seconds = bench::time_per_call([&] { relax_control_net(net.mesh, net.positions, 0); }, 0.5);
    std::printf("%6lld %8.2f %8s %10s %10.2f %12.3f\n", static_cast<long long>(c.id), worst_aspect_ratio(net.mesh, net.positions),
                refit_text, relaxed_text, worst_aspect_ratio(net.mesh, own.control.positions), seconds);
  }
  if (argc == 9) {
    const long mother = std::atol(argv[4]);
    const Eigen::Vector3d normal(std::atof(argv[5]), std::atof(argv[6]), std::atof(argv[7]));
    for (const CellFrame& c : frame.cells) {
      if (c.id != mother) continue;
      const ControlMesh net = net_of(c);
      const DivisionShapes d = divide_shape(LimitTessellator(net.mesh).tessellate(net.positions), normal, std::atof(argv[8]), ico);
      std::printf("cell %ld divided: daughters' aspect ratios %.2f and %.2f\n", mother, worst_aspect_ratio(ico.mesh, d.daughters[0]),
                  worst_aspect_ratio(ico.mesh, d.daughters[1]));
    }
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bench_remesh_frame: %s\n", e.what());
  return 1;
}
