#pragma once
// One message to and one from each neighbouring rank, of any length: the pattern the
// distributed preconditioner uses to fetch rows of the matrix from the ranks owning them.
#include <mpi.h>

#include <vector>

#include "parallel/mpi_check.hpp"

namespace activesurf {

template <typename T>
MPI_Datatype mpi_type();
template <>
inline MPI_Datatype mpi_type<long>() { return MPI_LONG; }
template <>
inline MPI_Datatype mpi_type<double>() { return MPI_DOUBLE; }

// Sends send[k] to ranks[k] and returns what ranks[k] sent (received[k]), for every k; every
// rank listed must list this one (the ghost relation is symmetric) and call this with the
// same tag. The lengths go first, so neither side needs to know the other's.
template <typename T>
std::vector<std::vector<T>> swap_with_neighbours(MPI_Comm comm, const std::vector<int>& ranks,
                                                 const std::vector<std::vector<T>>& send, int tag) {
  const std::size_t n = ranks.size();
  std::vector<long> out_sizes(n), in_sizes(n);
  std::vector<MPI_Request> requests(2 * n);
  for (std::size_t k = 0; k < n; ++k) {
    out_sizes[k] = static_cast<long>(send[k].size());
    check_mpi(MPI_Irecv(&in_sizes[k], 1, MPI_LONG, ranks[k], tag, comm, &requests[k]), "MPI_Irecv (message length)");
    check_mpi(MPI_Isend(&out_sizes[k], 1, MPI_LONG, ranks[k], tag, comm, &requests[n + k]), "MPI_Isend (message length)");
  }
  check_mpi(MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
  std::vector<std::vector<T>> received(n);
  for (std::size_t k = 0; k < n; ++k) {
    received[k].resize(static_cast<std::size_t>(in_sizes[k]));
    check_mpi(MPI_Irecv(received[k].data(), static_cast<int>(in_sizes[k]), mpi_type<T>(), ranks[k], tag + 1, comm,
                        &requests[k]),
              "MPI_Irecv");
    check_mpi(MPI_Isend(send[k].data(), static_cast<int>(send[k].size()), mpi_type<T>(), ranks[k], tag + 1, comm,
                        &requests[n + k]),
              "MPI_Isend");
  }
  check_mpi(MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
  return received;
}

}  // namespace activesurf
