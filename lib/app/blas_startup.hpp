#pragma once
// For every driver that factorises: the BLAS thread policy set before anything computes
// (assembly/blas_runtime.hpp), and --version naming the program and the BLAS it runs.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include <unistd.h>

#include "assembly/blas_runtime.hpp"
#include "version.hpp"

namespace activesurf {

// The thread policy and the BLAS's work buffers; on failure (OPENBLAS_NUM_THREADS not a count,
// no memory for the buffers) one line and exit 1. _Exit: a BLAS thread the user asked for may
// be waiting for memory forever, and a normal exit would wait for it. Call it first in main,
// before MPI_Init: a multi-threaded OpenBLAS that started threads nobody asked for is replaced
// by the same program started again with OPENBLAS_NUM_THREADS=1 (exec keeps the process, so
// an MPI launcher sees the same rank); if that fails the threads stay idle.
inline void configure_blas_or_exit(const std::string& program, char** argv) {
  if (blas_started_unrequested_threads()) {
    setenv("OPENBLAS_NUM_THREADS", "1", 1);
    setenv(blas_threads_default_marker, "1", 1);
    execv("/proc/self/exe", argv);
  }
  try {
    configure_blas(program);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
    std::fflush(stderr);
    std::_Exit(1);
  }
}

inline void add_version_flag(CLI::App& app) {
  app.set_version_flag(
      "--version", [name = app.get_name()] { return name + " " + version + "\n" + current_blas().describe(); },
      "print the version and the BLAS in use (library, build, threads)");
}

}  // namespace activesurf
