#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace activesurf {

// Counter-based random numbers: a value is a pure function of (seed, cell id, stream, k),
// so a run draws the same numbers for a cell whatever the order of events and, later, the
// number of MPI ranks. SplitMix64's finaliser (a bijective 64-bit mixer) applied to a
// combination of the counters; streams name the purpose (cycle time, division plane, ...).
enum class RandomStream : std::uint64_t {
  cycle_time = 1,
  division_plane = 2,
  initial_rotation = 3,
  initial_noise = 4,
};

inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Uniform in [0, 1) with 53 random bits.
inline double counter_uniform(std::uint64_t seed, std::uint64_t cell, RandomStream stream, std::uint64_t k = 0) {
  const std::uint64_t h = mix64(mix64(mix64(mix64(seed) ^ cell) ^ static_cast<std::uint64_t>(stream)) ^ k);
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

// A direction uniform on the unit sphere (Archimedes: z uniform in [-1, 1], the azimuth
// uniform), e.g. the normal of cell `cell`'s k-th division plane.
inline std::array<double, 3> counter_unit_vector(std::uint64_t seed, std::uint64_t cell, RandomStream stream,
                                                 std::uint64_t k = 0) {
  const double z = 2 * counter_uniform(seed, cell, stream, 2 * k) - 1;
  const double phi = 2 * 3.14159265358979323846 * counter_uniform(seed, cell, stream, 2 * k + 1);
  const double r = std::sqrt(std::max(0.0, 1 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

}  // namespace activesurf
