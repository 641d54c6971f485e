#pragma once
// The serial test systems (test_systems.hpp) distributed over MPI_COMM_WORLD, and the
// comparisons of distributed results with serial ones.
#include <mpi.h>

#include <memory>
#include <vector>

#include "parallel/distributed_system.hpp"
#include "parallel/petsc_preconditioner.hpp"
#include "support/test_systems.hpp"

namespace activesurf::testing {

inline int world_size() {
  int n = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

inline int rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

struct Distributed {
  std::unique_ptr<DistributedSystem> system;
  std::vector<double> y, yp;  // owned parts of the serial state
};

// The serial test system distributed over the world's ranks, partitioned along its contacts.
inline Distributed distribute(const TestSystem& t) {
  Distributed d;
  d.system = distribute_cells(MPI_COMM_WORLD, *t.system);
  d.y = owned_part(*t.system, *d.system, t.y.data());
  d.yp = owned_part(*t.system, *d.system, t.yp.data());
  d.system->update_contacts(d.y.data(), true);
  return d;
}

// Largest difference over all ranks between the owned rows `owned` and the serial rows `full`.
inline double owned_rows_difference(const MechanicsSystem& serial, const DistributedSystem& d,
                                    const std::vector<double>& full, const std::vector<double>& owned) {
  const std::vector<double> expected = owned_part(serial, d, full.data());
  double diff = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) diff = std::max(diff, std::abs(owned[i] - expected[i]));
  MPI_Allreduce(MPI_IN_PLACE, &diff, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return diff;
}

inline int total_ghosts(const DistributedSystem& d) {
  int n = static_cast<int>(d.ghost_cells().size());
  MPI_Allreduce(MPI_IN_PLACE, &n, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  return n;
}

// Four cells on a square, each adhering to two neighbours.
inline std::vector<Eigen::Vector3d> square_of_four() {
  return {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2.25, 0, 0), Eigen::Vector3d(0, 2.25, 0), Eigen::Vector3d(2.25, 2.25, 0)};
}

// Every distributed preconditioner this build has (PETSc's, at its default options, only in a
// build that found PETSc), for the trajectory tests' parameters.
inline std::vector<OwnedBlocks> distributed_preconditioners() {
  std::vector<OwnedBlocks> kinds = {OwnedBlocks::rank, OwnedBlocks::cells, OwnedBlocks::overlap};
  if (petsc_built()) kinds.push_back(OwnedBlocks::petsc);
  return kinds;
}

}  // namespace activesurf::testing
