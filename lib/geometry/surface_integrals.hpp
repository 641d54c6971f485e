#pragma once
#include <Eigen/Dense>

#include "geometry/surface_point.hpp"

namespace activesurf {

// Calls f(e, q, point, dS) at every quadrature point; dS = w_q |e_1 x e_2| / 2 is the
// quadrature-weighted area element (the reference triangle has area 1/2).
template <typename F>
void for_each_surface_point(const BasisTable& table, const Positions& X, F&& f) {
  const auto& rule = table.rule();
  for (int e = 0; e < table.num_elements(); ++e)
    for (int q = 0; q < table.num_points(); ++q) {
      const SurfacePoint p = evaluate_surface_point(table, e, q, X);
      f(e, q, p, 0.5 * rule.weights[q] * p.jacobian);
    }
}

struct SurfaceMeasures {
  double area = 0;
  double volume = 0;           // (1/3) int X . n dS, positive for an outward normal
  Eigen::Vector3d centroid;    // (1/A) int X dS, the area centroid
};

SurfaceMeasures measure_surface(const BasisTable& table, const Positions& X);

}  // namespace activesurf
