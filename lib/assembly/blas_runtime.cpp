#include "assembly/blas_runtime.hpp"

#include <dlfcn.h>
#include <sys/mman.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <vector>

namespace activesurf {
namespace {

// Looked up at run time, not linked: the report must also work for a BLAS that is not OpenBLAS,
// and must name the library the process actually resolves (the global scope, as UMFPACK's
// calls are bound), whatever the build linked.
template <class F>
F* lookup(const char* name) {
  return reinterpret_cast<F*>(dlsym(RTLD_DEFAULT, name));
}

using Dgemm = void(const char*, const char*, const int*, const int*, const int*, const double*, const double*,
                   const int*, const double*, const int*, const double*, double*, const int*);

// The count the user asked for, 0 when OPENBLAS_NUM_THREADS is unset.
int requested_threads() {
  const char* text = std::getenv("OPENBLAS_NUM_THREADS");
  if (!text) return 0;
  const std::string s(text);
  int n = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), n);
  if (error != std::errc() || end != s.data() + s.size() || n < 1)
    throw std::invalid_argument("OPENBLAS_NUM_THREADS='" + s + "' is not a positive integer (unset it for one BLAS thread)");
  return n;
}

// OpenBLAS 0.3.21 maps a work buffer of 128 MiB and a page for each thread that calls it,
// and retries a mapping that fails forever. The multi-threaded build's own threads map theirs
// when it is loaded; the calling thread's comes at its first call, so room for that one is
// tried first, and a process without it ends with a message instead.
constexpr std::size_t openblas_buffer_bytes = (std::size_t(128) << 20) + 4096;

void require_room_for_buffer() {
  // mmap, as the buffer is mapped (a malloc/free pair could be optimised away).
  void* room = mmap(nullptr, openblas_buffer_bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (room == MAP_FAILED) throw std::runtime_error("out of memory: no room for the BLAS work buffer (128 MiB)");
  munmap(room, openblas_buffer_bytes);
}

// One product large enough to take the general kernel path (OpenBLAS serves small products
// without its buffers) and to be split over every thread, so that each thread takes its
// buffer now, while memory is free, rather than in a factorisation when it may not be. A BLAS
// whose buffer is larger than the room tried above, or a thread of its own that found no room
// at load, would wait here forever: a watchdog ends the process with a message if the product
// has not returned in a generous time (it takes well under a second).
void take_work_buffers(int threads, const std::string& program) {
  auto* dgemm = lookup<Dgemm>("dgemm_");
  if (!dgemm) return;
  const int n = std::min(128 * std::max(threads, 1), 768);
  std::vector<double> a(std::size_t(n) * n, 1.0), c(std::size_t(n) * n, 0.0);
  const double one = 1.0, zero = 0.0;
  std::mutex mutex;
  std::condition_variable returned;
  bool done = false;
  constexpr int patience_s = 30;
  std::thread watchdog;
  try {
    watchdog = std::thread([&] {
      std::unique_lock lock(mutex);
      if (!returned.wait_for(lock, std::chrono::seconds(patience_s), [&] { return done; })) {
        // The calling thread is stuck inside the BLAS and cannot be unwound: end here.
        std::fprintf(stderr, "%s: out of memory: the BLAS did not get its work buffers in %d s\n", program.c_str(),
                     patience_s);
        std::_Exit(1);
      }
    });
  } catch (const std::system_error&) {
    throw std::runtime_error("out of memory: no room for a thread to watch the BLAS take its work buffers");
  }
  dgemm("N", "N", &n, &n, &n, &one, a.data(), &n, a.data(), &n, &zero, c.data(), &n);
  {
    std::lock_guard lock(mutex);
    done = true;
  }
  returned.notify_one();
  watchdog.join();
}

// OPENBLAS_NUM_THREADS as the user set it: 0 when unset or set by the drivers' restart.
int users_threads() {
  if (std::getenv(blas_threads_default_marker)) return 0;
  try {
    return requested_threads();
  } catch (const std::invalid_argument&) {
    return 0;  // reported by configure_blas
  }
}

}  // namespace

bool blas_started_unrequested_threads() {
  if (std::getenv("OPENBLAS_NUM_THREADS")) return false;
  const BlasRuntime r = current_blas();
  return r.threading == "pthreads" && r.threads > 1;
}

BlasRuntime current_blas() {
  BlasRuntime r;
  if (void* dgemm = dlsym(RTLD_DEFAULT, "dgemm_")) {
    Dl_info info{};
    if (dladdr(dgemm, &info) && info.dli_fname) {
      std::error_code ec;
      const auto real = std::filesystem::canonical(info.dli_fname, ec);
      r.library = ec ? info.dli_fname : real.string();
    }
  } else {
    r.library = "none loaded";
  }
  auto* config = lookup<char*()>("openblas_get_config");
  auto* parallel = lookup<int()>("openblas_get_parallel");
  auto* threads = lookup<int()>("openblas_get_num_threads");
  if (config && parallel && threads) {
    r.config = config();
    const int p = parallel();
    r.threading = p == 0 ? "serial" : p == 1 ? "pthreads" : p == 2 ? "OpenMP" : "unknown";
    r.threads = threads();
  } else {
    r.threading = "unknown";
  }
  r.requested = users_threads();
  return r;
}

std::string BlasRuntime::describe() const {
  std::string s = "BLAS: " + (config.empty() ? std::string("not OpenBLAS") : config) + ", " + threading + " build, " +
                  std::to_string(threads) + (threads == 1 ? " thread" : " threads");
  if (requested > 0 && requested != threads)
    s += " (OPENBLAS_NUM_THREADS=" + std::to_string(requested) + " cannot be honoured by this build)";
  return s + ", from " + library;
}

BlasRuntime configure_blas(const std::string& program) {
  const int requested = requested_threads();
  if (auto* set_threads = lookup<void(int)>("openblas_set_num_threads")) set_threads(requested > 0 ? requested : 1);
  const BlasRuntime runtime = current_blas();
  if (!runtime.config.empty()) require_room_for_buffer();
  take_work_buffers(runtime.threads, program);
  return runtime;
}

}  // namespace activesurf
