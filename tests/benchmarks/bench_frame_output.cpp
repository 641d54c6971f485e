// What a distributed run's frame output costs, to choose between gathering a frame on rank 0
// (what activesurf-run does) and parallel HDF5 (every rank writing her own cells): the
// gather of one frame's numbers from the ranks (MPI_Gatherv, each rank holding her share of
// the cells) and rank 0's write of it (TrajectoryWriter::append), for the cells of one frame
// of a run file. Parallel HDF5 could save at most the gather, and would share the write.
//   mpirun -np N bench_frame_output RUN.h5 FRAME [OUT.h5]
// Prints figures, asserts nothing.
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <exception>

#include "bench_mpi.hpp"
#include "bench_timing.hpp"
#include "geometry/limit_tessellation.hpp"
#include "io/trajectory_file.hpp"
#include "mesh/triangle_mesh.hpp"

using namespace activesurf;

namespace {

TrajectoryWriter::CellTopology topology_of(const CellFrame& c) {
  const int n = static_cast<int>(c.positions.size() / 3);
  const TriangleMesh mesh(n, triangles_from_flat(c.triangles, n));
  const LimitTessellator surface(mesh);  // holds a reference to mesh
  return {n, c.triangles, surface.num_points(), flat_triangles(surface.triangles()), c.id, c.lineage};
}

int run(int argc, char** argv, int rank, int ranks) {
  const TrajectoryFrame frame = read_trajectory_frame(argv[1], std::atoi(argv[2]));
  const std::string out = argc > 3 ? argv[3] : "bench_frame_output.h5";
  // A cell's numbers as a run sends them (scalars, control and limit positions and
  // velocities); the cells dealt round robin.
  std::vector<double> mine;
  std::vector<int> counts(ranks, 0);
  for (std::size_t c = 0; c < frame.cells.size(); ++c) {
    const CellFrame& f = frame.cells[c];
    const int n = static_cast<int>(6 + f.positions.size() + f.velocities.size() + f.surface_positions.size() +
                                   f.surface_velocities.size());
    counts[c % ranks] += n;
    if (static_cast<int>(c % ranks) != rank) continue;
    mine.insert(mine.end(), 6, f.pressure);  // the six scalars (their values do not matter here)
    for (const auto* v : {&f.positions, &f.velocities, &f.surface_positions, &f.surface_velocities})
      mine.insert(mine.end(), v->begin(), v->end());
  }
  std::vector<int> displacements(ranks, 0);
  for (int r = 1; r < ranks; ++r) displacements[r] = displacements[r - 1] + counts[r - 1];
  std::vector<double> all(rank == 0 ? displacements.back() + counts.back() : 0);
  auto gather = [&] {
    MPI_Gatherv(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, all.data(), counts.data(),
                displacements.data(), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  };
  MPI_Barrier(MPI_COMM_WORLD);
  double gather_s = bench::time_per_call(gather, 0.5);
  MPI_Allreduce(MPI_IN_PLACE, &gather_s, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  if (rank == 0) {
    std::vector<TrajectoryWriter::CellTopology> cells;
    for (const CellFrame& c : frame.cells) cells.push_back(topology_of(c));
    TrajectoryWriter writer(out, cells, {{"bench", "bench_frame_output"}});
    const std::vector<double> statistics(8, 0.0);
    TrajectoryFrame f = frame;
    const double write_s = bench::time_per_call([&] {
      f.time += 1;
      writer.append(f, statistics);
    });
    std::printf("%s frame %s: %zu cells, %.3g MB of numbers a frame, %d ranks\n", argv[1], argv[2],
                frame.cells.size(), 8e-6 * static_cast<double>(all.size()), ranks);
    std::printf("seconds a frame: gather on rank 0 %.4g, write by rank 0 %.4g (%d frames written)\n", gather_s,
                write_s, writer.frames());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return bench::run_under_mpi(argc, argv, "bench_frame_output", "mpirun -np N bench_frame_output RUN.h5 FRAME [OUT.h5]", 3, 4,
                              [&](int rank, int ranks) { return run(argc, argv, rank, ranks); });
}
