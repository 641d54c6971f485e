#pragma once
// The serial test systems (test_systems.hpp) distributed over MPI_COMM_WORLD, and the
// comparisons of distributed results with serial ones.
#include <mpi.h>

#include <memory>
#include <vector>

#include "parallel/cell_partition.hpp"
#include "parallel/distributed_system.hpp"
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

// This rank's part of a serial vector.
inline std::vector<double> owned_part(const MechanicsSystem& serial, const DistributedSystem& d, const double* full) {
  std::vector<double> out;
  for (int c : d.owned_cells()) out.insert(out.end(), full + serial.first_dof(c), full + serial.first_dof(c) + serial.cell(c).num_dofs());
  return out;
}

// The serial test system distributed over the world's ranks, partitioned along its contacts.
inline Distributed distribute(const TestSystem& t) {
  const MechanicsSystem& s = *t.system;
  std::vector<CellModel> models;
  std::vector<int> weights;
  for (int c = 0; c < s.num_cells(); ++c) {
    models.push_back(s.cell(c));
    weights.push_back(s.cell(c).num_vertices());
  }
  std::vector<std::pair<int, int>> contacts;
  for (const auto& p : s.contacts()) contacts.push_back({p.cell_i, p.cell_j});
  Distributed d;
  d.system = std::make_unique<DistributedSystem>(MPI_COMM_WORLD, models, partition_cells(weights, contacts, world_size()),
                                                 test_adhesion_model());
  d.y = owned_part(s, *d.system, t.y.data());
  d.yp = owned_part(s, *d.system, t.yp.data());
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

}  // namespace activesurf::testing
