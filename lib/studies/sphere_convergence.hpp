#pragma once
#include <vector>

#include "subdivision/quadrature.hpp"

namespace activesurf {

// Errors of the Loop limit surface of a fitted icosphere (fit_sphere) against the exact
// sphere of radius R: the basis of the geometry convergence test and report.
struct FittedSphereErrors {
  int level = 0;
  int num_vertices = 0;
  double h = 0;                 // mean control-mesh edge length
  double area_error = 0;        // |A - 4 pi R^2| / (4 pi R^2)
  double volume_error = 0;      // |V - 4 pi R^3 / 3| / (4 pi R^3 / 3)
  double total_curvature_error = 0;  // |int H dS - 8 pi R| / (8 pi R)
  double curvature_l2_error = 0;   // ||H - 2/R||_L2 / ||2/R||_L2 over the limit surface
  double curvature_max_error = 0;  // max over quadrature points of |H - 2/R| / (2/R)
};

FittedSphereErrors fitted_sphere_errors(int level, double radius, const QuadratureRule& rule);

// Observed convergence orders log(e_k / e_{k+1}) / log(h_k / h_{k+1}) between successive
// entries; result[k] belongs to the pair (k, k+1).
std::vector<double> observed_orders(const std::vector<double>& h, const std::vector<double>& error);

}  // namespace activesurf
