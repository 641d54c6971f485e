#pragma once
#include <vector>

#include "assembly/cell_factory.hpp"
#include "assembly/sundials_support.hpp"
#include "studies/sphere_flow_solution.hpp"

namespace activesurf {

// One mesh level of the single-sphere flow validation (paper Sec. 3.1): the instantaneous
// flow of a fitted sphere with a tension pattern and imposed pressure, against the analytic
// solution.
//
// Two errors are reported. `error` compares the full numerical velocity with the analytic
// one. `gradient_error` compares the flow driven by the tension *gradient* alone — the
// numerical velocity minus that of the same discrete sphere with the pattern's uniform part
// only — with the analytic counterpart. The flow equations are linear in the forcing, so
// the difference removes exactly the flow that uniform tension, pressure and bending drive
// on the discrete surface's own geometric error (nonzero near the 12 valence-5 vertices,
// where Loop surfaces carry a mesh-independent curvature defect; bending amplifies it by
// ~h^-4, so the full error grows under refinement when kappa > 0). See docs/sphere-flow.md.
struct SphereFlowLevel {
  int level = 0;
  double h = 0;               // mean control-mesh edge length
  double error = 0;           // relative L2 error of the velocity
  double gradient_error = 0;  // relative L2 error of the tension-gradient-driven velocity
  double low_mode_error = 0;  // the full error's part in vector harmonics of degree <= 8
  Eigen::Matrix3Xd positions, velocities;
  std::vector<Triangle> triangles;
};

struct SphereFlowSetup {
  SphereFlowParameters physics;  // radius, eta, xi, kappa, c0, imposed pressure, pattern
  int quadrature_points = 6;
  SphereFit sphere_fit = SphereFit::limit_points;  // how the initial sphere's control points are found
};

SphereFlowLevel run_sphere_flow_level(int level, const SphereFlowSetup& setup, SUNContext ctx);

}  // namespace activesurf
