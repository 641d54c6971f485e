#include "studies/work_precision.hpp"

#include <chrono>
#include <cmath>
#include <limits>

namespace activesurf {
namespace {

struct Trajectory {
  std::vector<std::vector<double>> states;
  double wall = 0;
  SolverStatistics stats;
};

// Output times as in Simulation::run; with adhesion the contact list is rebuilt at its
// events, as there.
Trajectory integrate(const Scenario& s, const BuiltSystem& built, Integrator& integrator) {
  Trajectory tr;
  const auto t0 = std::chrono::steady_clock::now();
  MechanicsSystem& sys = *built.system;
  sys.update_contacts(built.y0.data(), true);
  if (s.adhesion_depth > 0) integrator.set_event_functions({[&sys](const double* y) { return sys.contact_margin(y); }});
  integrator.initialize(0.0, built.y0);
  tr.states.push_back(integrator.state());
  for (int k = 1;; ++k) {
    const double t = std::min(k * s.output_interval, s.t_end);
    if (t <= integrator.time() + 1e-12) break;
    while (integrator.advance_to(t)) sys.update_contacts(integrator.state().data());
    tr.states.push_back(integrator.state());
  }
  tr.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  tr.stats = integrator.statistics();
  return tr;
}

double max_position_error(const MechanicsSystem& sys, const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0;
  for (int c = 0; c < sys.num_cells(); ++c)
    for (int i = 0; i < 3 * sys.cell(c).num_vertices(); ++i)
      e = std::max(e, std::abs(a[sys.first_dof(c) + i] - b[sys.first_dof(c) + i]));
  return e;
}

}  // namespace

WorkPrecisionStudy run_work_precision(const Scenario& scenario, const std::vector<double>& tolerances,
                                      const std::vector<double>& time_steps, double reference_tolerance) {
  const BuiltSystem built = build_system(scenario);
  const MechanicsSystem& sys = *built.system;
  IdaOptions ref_options = scenario.ida;
  ref_options.relative_tolerance = reference_tolerance;
  ref_options.absolute_tolerance = reference_tolerance * 1e-2;
  IdaIntegrator ref_ida(sys, ref_options);
  const Trajectory ref = integrate(scenario, built, ref_ida);

  WorkPrecisionStudy study{reference_tolerance, {}};
  auto measure = [&](const std::string& method, double parameter, Integrator& integrator) {
    Trajectory tr;
    try {
      tr = integrate(scenario, built, integrator);
    } catch (const SolverError& e) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      study.points.push_back({method, parameter, nan, nan, nan, nan, integrator.statistics(), e.what()});
      return;
    }
    WorkPrecisionPoint p{method, parameter, 0, 0, 0, tr.wall, tr.stats, ""};
    p.final_error = max_position_error(sys, tr.states.back(), ref.states.back());
    for (std::size_t k = 0; k < tr.states.size() && k < ref.states.size(); ++k)
      p.trajectory_error = std::max(p.trajectory_error, max_position_error(sys, tr.states[k], ref.states[k]));
    for (int c = 0; c < sys.num_cells(); ++c)
      if (sys.pressure_dof(c) >= 0)
        p.pressure_error = std::max(p.pressure_error, std::abs(tr.states.back()[sys.pressure_dof(c)] -
                                                               ref.states.back()[sys.pressure_dof(c)]));
    study.points.push_back(p);
  };
  for (double tol : tolerances) {
    IdaOptions o = scenario.ida;
    o.relative_tolerance = tol;
    o.absolute_tolerance = tol * 1e-2;
    IdaIntegrator ida(sys, o);
    measure("ida", tol, ida);
  }
  for (double dt : time_steps) {
    EulerOptions o = scenario.euler;
    o.dt = dt;
    SemiImplicitEuler euler(sys, o);
    measure("euler", dt, euler);
  }
  return study;
}

}  // namespace activesurf
