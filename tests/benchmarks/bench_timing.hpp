#pragma once
// Wall-clock helpers shared by the benchmarks (which print figures and assert nothing).
#include <chrono>

namespace bench {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Runs f repeatedly for at least `budget` seconds; returns seconds per call.
template <typename F>
double time_per_call(F&& f, double budget = 1.0) {
  int calls = 0;
  const auto t0 = Clock::now();
  double elapsed = 0;
  do {
    f();
    ++calls;
    elapsed = seconds_since(t0);
  } while (elapsed < budget);
  return elapsed / calls;
}

}  // namespace bench
