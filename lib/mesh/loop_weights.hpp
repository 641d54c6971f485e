#pragma once
#include <cmath>
#include <numbers>

namespace activesurf {

// Loop's vertex-rule weight: a vertex of valence n moves to (1 - n beta) X_v + beta * (sum of
// its one-ring). Used by subdivision (exact evaluation) and by the icosphere generator.
inline double loop_vertex_beta(int n) {
  const double c = 3.0 / 8.0 + 0.25 * std::cos(2.0 * std::numbers::pi / n);
  return (5.0 / 8.0 - c * c) / n;
}

}  // namespace activesurf
