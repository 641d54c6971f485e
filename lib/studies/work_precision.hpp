#pragma once
#include <string>
#include <vector>

#include "simulation/scenario.hpp"

namespace activesurf {

// One integration of a scenario for the adaptive-vs-fixed study.
struct WorkPrecisionPoint {
  std::string method;   // "ida" or "euler"
  double parameter;     // relative tolerance (ida) or dt (euler)
  double final_error;   // max |X - X_ref| over control points at t_end
  double pressure_error;       // max |P - P_ref| over cells at t_end (0 when none constrained)
  double trajectory_error;     // max over output times of max |X - X_ref|
  double wall_seconds;
  SolverStatistics stats;
  std::string failure;  // why the integration failed ("" when it succeeded; errors are NaN then)
};

struct WorkPrecisionStudy {
  double reference_tolerance;
  std::vector<WorkPrecisionPoint> points;
};

// Runs the scenario with IDA at each tolerance and Euler at each dt, and measures errors
// against IDA at `reference_tolerance` (positions and pressures at the output times). A run
// that fails (e.g. Euler steps too long for the contact) is recorded with its reason; a
// failing reference throws.
WorkPrecisionStudy run_work_precision(const Scenario& scenario, const std::vector<double>& tolerances,
                                      const std::vector<double>& time_steps, double reference_tolerance);

}  // namespace activesurf
