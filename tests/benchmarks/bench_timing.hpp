#pragma once
// Wall-clock helpers shared by the benchmarks (which print figures and assert nothing).
#include <algorithm>
#include <chrono>

namespace bench {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Runs f repeatedly for at least `budget` seconds (and at least 3 times); returns the
// fastest call. The machines this runs on are shared virtual machines whose speed varies by
// tens of per cent from one second to the next: the minimum is the reproducible figure.
template <typename F>
double time_per_call(F&& f, double budget = 1.0) {
  int calls = 0;
  const auto t0 = Clock::now();
  double best = 1e300;
  do {
    const auto t = Clock::now();
    f();
    best = std::min(best, seconds_since(t));
    ++calls;
  } while (calls < 3 || seconds_since(t0) < budget);
  return best;
}

}  // namespace bench
