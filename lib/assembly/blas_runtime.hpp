#pragma once
// The BLAS this process runs (the one UMFPACK's fronts call) and its thread policy.
//
// Which library that is depends on how the program was built (CMake ACTIVESURF_BLAS) and, for
// a `system` build, on the machine's alternatives; LD_PRELOAD can replace it as well. So the
// report is read from the running process, not from the build: the file that provides dgemm_
// and, for OpenBLAS, its own account of its build and threads.
#include <string>

namespace activesurf {

struct BlasRuntime {
  std::string library;    // the file behind dgemm_ (symbolic links resolved)
  std::string config;     // OpenBLAS's build description, empty for another BLAS
  std::string threading;  // "serial", "pthreads", "OpenMP", or "unknown" for another BLAS
  int threads = 1;        // threads a BLAS call may use
  int requested = 0;      // OPENBLAS_NUM_THREADS as the user set it; 0 when unset or set by the restart below
  std::string describe() const;  // one line for --version and the run summary
};

// What the process runs now.
BlasRuntime current_blas();

// The multi-threaded OpenBLAS starts its threads when it is loaded, one per core unless
// OPENBLAS_NUM_THREADS says otherwise, and each maps its 128 MiB work buffer at once (retrying
// forever when it cannot). Setting the count later stops them from working, not from existing.
// True when that happened: a pthreads OpenBLAS with more than one thread that nobody asked for.
// The drivers then start themselves again with OPENBLAS_NUM_THREADS=1 (blas_startup.hpp).
bool blas_started_unrequested_threads();

// The environment variable that marks OPENBLAS_NUM_THREADS as set by that restart rather than
// by the user (BlasRuntime::requested counts only the user's).
inline constexpr const char* blas_threads_default_marker = "ACTIVESURF_BLAS_THREADS_DEFAULTED";

// Called by every driver before anything else computes. One BLAS thread per process (an MPI
// rank is a process) unless OPENBLAS_NUM_THREADS asks for another count. Then one BLAS call
// takes OpenBLAS's work buffers while memory is free: OpenBLAS 0.3.21 retries a buffer it
// cannot get forever, so a run that later ran out of memory in a factorisation would spin
// instead of ending with its message. Throws std::invalid_argument for an OPENBLAS_NUM_THREADS
// that is not a positive integer and std::runtime_error ("out of memory: ...") when the buffers
// do not fit; a BLAS that still waits for memory ends the process with a message naming
// `program` (it cannot be unwound from inside the BLAS).
BlasRuntime configure_blas(const std::string& program);

}  // namespace activesurf
