#pragma once
// Every rank's vector, concatenated in rank order, on every rank (counts need not be known).
#include <mpi.h>

#include <vector>

#include "parallel/mpi_check.hpp"

namespace activesurf {

template <class T>
std::vector<T> all_gathered(MPI_Comm comm, const std::vector<T>& mine, MPI_Datatype type, const char* what) {
  int ranks = 1;
  check_mpi(MPI_Comm_size(comm, &ranks), "MPI_Comm_size");
  const int count = static_cast<int>(mine.size());
  std::vector<int> counts(ranks), displacements(ranks, 0);
  check_mpi(MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm), what);
  for (int r = 1; r < ranks; ++r) displacements[r] = displacements[r - 1] + counts[r - 1];
  std::vector<T> all(displacements.back() + counts.back());
  check_mpi(MPI_Allgatherv(mine.data(), count, type, all.data(), counts.data(), displacements.data(), type, comm), what);
  return all;
}

}  // namespace activesurf
