#pragma once
// The frame of the MPI benchmarks: MPI set up around the benchmark's body, its arguments
// checked, its failure reported.
#include <mpi.h>

#include <cstdio>
#include <exception>

namespace bench {

// Runs body(rank, ranks) between MPI_Init and MPI_Finalize, so that everything the body
// builds (PETSc's objects among them) is freed before MPI ends. With fewer than min_args or
// more than max_args arguments (argv[0] counted), rank 0 prints `usage` and every rank
// returns 2; an exception is printed with `name` and aborts every rank.
template <typename Body>
int run_under_mpi(int argc, char** argv, const char* name, const char* usage, int min_args, int max_args, Body body) {
  MPI_Init(&argc, &argv);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  int code = 2;
  if (argc < min_args || argc > max_args) {
    if (rank == 0) std::fprintf(stderr, "usage: %s\n", usage);
  } else {
    try {
      code = body(rank, ranks);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", name, e.what());
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
  }
  MPI_Finalize();
  return code;
}

}  // namespace bench
