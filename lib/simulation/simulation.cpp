#include "simulation/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "events/contact_list_event.hpp"
#include "parallel/distributed_euler.hpp"
#include "parallel/distributed_ida.hpp"
#include "parallel/distributed_support.hpp"
#include "parallel/mpi_check.hpp"
#include "parallel/replicated_state_integrator.hpp"
#include "simulation/founding_population.hpp"
#include "simulation/owners_compute.hpp"
#include "simulation/xdmf_writer.hpp"
#include "subdivision/quadrature.hpp"
#include "version.hpp"

namespace activesurf {

Simulation::Simulation(Scenario scenario) : scenario_(std::move(scenario)), cells_(founding_population(scenario_)) {
  auto reparametrisation = std::make_unique<ReparametrisationEvent>(
      scenario_.reparametrisation_threshold, scenario_.reparametrisation_period, scenario_.reparametrisation);
  auto division = std::make_unique<DivisionEvent>(scenario_.growth);
  auto remeshing = std::make_unique<RemeshingEvent>(scenario_.remesh_aspect_ratio, scenario_.remesh_on_icosphere);
  reparametrisation_ = reparametrisation.get();
  division_ = division.get();
  remeshing_ = remeshing.get();
  // Division first (daughters are born on fresh meshes), then the mesh events on every cell.
  auto contact_list = std::make_unique<ContactListEvent>();
  contact_list_ = contact_list.get();
  events_.push_back(std::move(contact_list));
  events_.push_back(std::move(division));
  events_.push_back(std::move(reparametrisation));
  events_.push_back(std::move(remeshing));
  make_integrator();
  const MechanicsSystem& sys = *cells_.system;
  // The interaction double sum resolves the potential only if its points lie closer than l
  // (docs/user-guide.md): estimate their spacing as sqrt(area / points).
  if (scenario_.adhesion_depth > 0)
    for (int c = 0; c < sys.num_cells(); ++c) {
      const double points = static_cast<double>(sys.cell(c).table->num_elements()) *
                            triangle_rule(scenario_.adhesion_quadrature_points).size() *
                            std::pow(4.0, scenario_.adhesion_quadrature_subdivisions);
      const double spacing = std::sqrt(sys.area(c, cells_.y.data()) / points);
      if (spacing > scenario_.adhesion_width) {
        char buf[400];
        std::snprintf(buf, sizeof buf,
                      "cell %ld: its interaction points lie ~%.3g apart, more than the potential width l = %.3g; "
                      "the contact may wrinkle and intersect (refine the mesh or raise adhesion.quadrature_subdivisions)",
                      static_cast<long>(sys.cell_id(c)), spacing, scenario_.adhesion_width);
        warnings_.push_back(buf);
      }
    }
}

void Simulation::add_event(std::unique_ptr<Event> event) {
  events_.push_back(std::move(event));
  set_event_functions();
}

void Simulation::make_integrator() {
  if (comm_ != MPI_COMM_NULL) {
    ReplicatedStateIntegrator::Factory make;
    if (scenario_.method == "ida")
      make = [o = scenario_.ida](DistributedSystem& d) { return std::make_unique<DistributedIdaIntegrator>(d, o); };
    else
      make = [o = scenario_.euler](DistributedSystem& d) { return std::make_unique<DistributedEuler>(d, o); };
    integrator_ = std::make_unique<ReplicatedStateIntegrator>(comm_, *cells_.system, std::move(make));
  } else if (scenario_.method == "ida")
    integrator_ = std::make_unique<IdaIntegrator>(*cells_.system, scenario_.ida);
  else
    integrator_ = std::make_unique<SemiImplicitEuler>(*cells_.system, scenario_.euler);
  set_event_functions();
}

void Simulation::distribute_over(MPI_Comm comm) {
  // Distributed runs solve with GMRES and the distributed preconditioner: a direct solver
  // asked for by name cannot run there, and is refused rather than ignored.
  const LinearSolverKind kind = scenario_.ida.linear_solver.kind;
  if (kind == LinearSolverKind::klu || kind == LinearSolverKind::umfpack)
    throw ConfigError("integrator.linear_solver: '" + linear_solver_name(kind) +
                      "' cannot run distributed (mpirun or --distributed): use 'krylov' or 'auto', with "
                      "integrator.distributed_preconditioner");
  if (scenario_.ida.linear_solver.krylov_overlap > 0)
    throw ConfigError("integrator.krylov_overlap: serial runs only; distributed runs take "
                      "integrator.distributed_preconditioner: overlap (one layer)");
  comm_ = comm;
  check_mpi(MPI_Comm_rank(comm_, &rank_), "MPI_Comm_rank");
  contact_list_->stop_the_integrator(false);
  make_integrator();
}

int Simulation::repartitions() const {
  const ReplicatedStateIntegrator* r = replicated();
  return r ? r->repartitions() : 0;
}

bool Simulation::failed_anywhere(bool ok) const {
  return comm_ == MPI_COMM_NULL ? !ok : failed_on_any_rank(comm_, ok);
}

// The events' root functions read the current cells of the system, whatever they are.
void Simulation::set_event_functions() {
  std::vector<CellEventFunction> g;
  for (const auto& e : events_)
    for (auto& f : e->root_functions(cells_)) g.push_back(std::move(f));
  integrator_->set_cell_event_functions(*cells_.system, g);
}

double Simulation::next_event_stop() const {
  double next = std::numeric_limits<double>::infinity();
  for (const auto& e : events_) next = std::min(next, e->next_stop(cells_));
  return next;
}

void Simulation::share_work_by_owners() {
  if (comm_ == MPI_COMM_NULL) return;
  std::map<CellId, int> owners;
  if (const DistributedSystem* d = distributed())
    for (int c = 0; c < cells_.system->num_cells(); ++c) owners[cells_.system->cell_id(c)] = d->owner(c);
  cells_.work = std::make_shared<OwnersCompute>(comm_, std::move(owners));
}

std::optional<Simulation::Outcome> Simulation::handle_events(double t, const std::vector<double>& times) {
  cells_.y = integrator_->state();
  share_work_by_owners();
  bool changed = false;
  for (const auto& e : events_) {
    std::optional<EventOutcome> did = e->apply(t, cells_);
    if (!did) continue;
    changed = true;
    log_.push_back({t, did->description});
    if (!did->stop.empty())
      return Outcome{Outcome::surfaces_intersect, "stopped: " + did->stop + "; the last state before it is frame " +
                                                      std::to_string(times.size() - 1) + " (t = " +
                                                      std::to_string(times.back()) + ") in " + scenario_.output};
  }
  if (!changed) return std::nullopt;
  // The state (perhaps the cells) changed: a new contact list for it, and the integrator
  // restarts there (IDAReInit + IDACalcIC; the pressures re-solved).
  cells_.system->update_contacts(cells_.y.data(), true);
  integrator_->initialize(t, cells_.y);
  return std::nullopt;
}

void Simulation::restart_from(const std::string& h5_path, int frame) {
  const TrajectoryFrame f = read_trajectory_frame(h5_path, frame);
  const MechanicsSystem& sys = *cells_.system;
  bool founders = static_cast<int>(f.cells.size()) == sys.num_cells();
  for (std::size_t c = 0; founders && c < f.cells.size(); ++c) founders = f.cells[c].id == sys.cell_id(static_cast<int>(c));
  // The scenario's cells, but some on a mesh of their own (remeshed): rebuilt from the file
  // when the scenario remeshes (otherwise a mesh that is not the scenario's is refused below).
  bool own_meshes = false;
  for (std::size_t c = 0; founders && c < f.cells.size(); ++c)
    own_meshes = own_meshes || f.cells[c].triangles != flat_triangles(sys.cell(static_cast<int>(c)).mesh->triangles());
  if ((!founders && scenario_.growth.divides()) || (founders && own_meshes && remeshes_cells())) {
    rebuild_from_frame(f, h5_path);
  } else {
    if (static_cast<int>(f.cells.size()) != sys.num_cells())
      throw std::runtime_error(h5_path + ": restart file has " + std::to_string(f.cells.size()) +
                               " cells, the scenario " + std::to_string(sys.num_cells()));
    for (int c = 0; c < sys.num_cells(); ++c) {
      const int n = sys.cell(c).num_vertices();
      if (static_cast<int>(f.cells[c].positions.size()) != 3 * n)
        throw std::runtime_error(h5_path + ": cell " + std::to_string(c) + " has " +
                                 std::to_string(f.cells[c].positions.size() / 3) + " vertices in the restart file, " +
                                 std::to_string(n) + " in the scenario");
      std::copy(f.cells[c].positions.begin(), f.cells[c].positions.end(), cells_.y.begin() + sys.first_dof(c));
      if (sys.pressure_dof(c) >= 0) cells_.y[sys.pressure_dof(c)] = f.cells[c].pressure;
    }
  }
  t0_ = f.time;
  // The source's counters carry on in the new file's /statistics and in statistics().
  const auto& r = f.statistics;
  earlier_ = SolverStatistics{};
  if (r.size() >= 7) {
    earlier_.steps = long(r[0]), earlier_.residual_evaluations = long(r[1]), earlier_.jacobian_evaluations = long(r[2]);
    earlier_.linear_setups = long(r[3]), earlier_.nonlinear_iterations = long(r[4]);
    earlier_.nonlinear_failures = long(r[5]), earlier_.error_test_failures = long(r[6]);
  }
}

std::optional<Simulation::Outcome> Simulation::at_rest(double t) {
  char buf[240];
  if (scenario_.equilibrium_speed > 0) {
    const double speed = shape_speed(integrator_->state(), integrator_->state_derivative());
    if (speed < scenario_.equilibrium_speed) {
      std::snprintf(buf, sizeof buf, "equilibrium at t = %g (shape speed %.3g < %.3g)", t, speed,
                    scenario_.equilibrium_speed);
      return Outcome{Outcome::equilibrium, buf};
    }
  }
  if (scenario_.equilibrium_rate > 0) {
    const std::optional<ObservableRate> fastest = fastest_relative_rate(last_observables_, current_observables_);
    last_observables_ = current_observables_;
    if (fastest && fastest->rate < scenario_.equilibrium_rate) {
      std::snprintf(buf, sizeof buf, "equilibrium at t = %g (fastest observable change %.3g per tau, the %s, < %.3g)",
                    t, fastest->rate, fastest->what.c_str(), scenario_.equilibrium_rate);
      return Outcome{Outcome::equilibrium, buf};
    }
  }
  return std::nullopt;
}

Simulation::Outcome Simulation::run(const std::function<void(const Progress&)>& progress) {
  const MechanicsSystem& sys = *cells_.system;
  // Before any distribution (the partition follows the contact list): the ranks share the
  // cells by id.
  share_work_by_owners();
  if (const std::string hit = cells_.intersections(cells_.y); !hit.empty())
    return {Outcome::surfaces_intersect, "the initial surfaces intersect (" + hit + "): move the cells apart"};
  // Consistent initial conditions first: a state IDA cannot start from leaves no empty file.
  cells_.system->update_contacts(cells_.y.data(), true);
  try {
    integrator_->initialize(t0_, cells_.y);
  } catch (const SolverError& e) {
    return {Outcome::solver_failure, std::string("cannot start the integration: ") + e.what() + "; nothing was written"};
  }
  for (const auto& e : events_) e->begin(t0_);
  std::vector<TrajectoryWriter::CellTopology> topo;
  if (writes_output())
    for (int c = 0; c < sys.num_cells(); ++c) topo.push_back(topology(c));
  const std::vector<std::pair<std::string, std::string>> metadata = {
      {"configuration", scenario_.resolved},
      {"code", std::string("activesurf ") + version},
      {"units", "lengths in l, tensions in gamma_bar, times in tau = eta / gamma_bar "
                "(the scenario's numbers are used as given)"}};
  // Rank 0 writes; the others take part in everything else (distribute_over). A file that
  // cannot be created stops every rank with rank 0's reason.
  std::unique_ptr<TrajectoryWriter> writer;
  std::string write_error;
  if (comm_ == MPI_COMM_NULL) {
    writer = std::make_unique<TrajectoryWriter>(scenario_.output, topo, metadata);
  } else {
    if (writes_output()) try {
        writer = std::make_unique<TrajectoryWriter>(scenario_.output, topo, metadata);
      } catch (const std::exception& e) {
        write_error = e.what();
      }
    if (failed_anywhere(write_error.empty()))
      throw std::runtime_error(write_error.empty() ? "rank 0 could not create " + scenario_.output : write_error);
  }
  const std::string xdmf = xdmf_sidecar_path(scenario_.output);
  std::vector<double> times;
  auto stats_row = [&] {
    const SolverStatistics s = statistics();
    return std::vector<double>{double(s.steps), double(s.residual_evaluations), double(s.jacobian_evaluations),
                               double(s.linear_setups), double(s.nonlinear_iterations), double(s.nonlinear_failures),
                               double(s.error_test_failures), s.last_step};
  };
  const std::function<void(double)> output = [&](double t) {
    last_surfaces_ = frame_surfaces(integrator_->state());
    const TrajectoryFrame frame = frame_at(t, integrator_->state(), integrator_->state_derivative(), last_surfaces_);
    if (writer) {
      try {
        // Cells born (divisions) or remeshed since the last frame get their groups first.
        std::vector<TrajectoryWriter::CellTopology> living;
        for (int c = 0; c < sys.num_cells(); ++c) living.push_back(topology(c));
        writer->prepare(living);
        writer->append(frame, stats_row());
      } catch (const TrajectoryWriteError& e) {
        write_error = e.what();
      }
    }
    if (failed_anywhere(write_error.empty()))
      throw TrajectoryWriteError(write_error.empty() ? "rank 0 could not write the frame at t = " + std::to_string(t)
                                                     : write_error);
    times.push_back(t);
    if (writer) write_xdmf(xdmf, scenario_.output, times, writer->cells());
  };

  try {
    output(t0_);
    last_observables_ = current_observables_;
    return advance(times, output, progress);
  } catch (const TrajectoryWriteError& e) {
    const int kept = static_cast<int>(times.size());
    return {Outcome::output_failure, std::string(e.what()) + "; " +
                                         (kept > 0 ? "frames 0 to " + std::to_string(kept - 1) + " (t = " +
                                                         std::to_string(times.back()) + ") are complete in "
                                                   : "no frame is in ") + scenario_.output};
  }
}

Simulation::Outcome Simulation::advance(const std::vector<double>& times,
                                        const std::function<void(double)>& output,
                                        const std::function<void(const Progress&)>& progress) {
  const double dt_out = scenario_.output_interval;
  for (int k = 1;; ++k) {
    const double t_out = std::min(t0_ + k * dt_out, scenario_.t_end);
    if (t_out <= integrator_->time() + 1e-12 * std::max(1.0, std::abs(t_out))) break;
    try {
      // An event stops the integrator early, at a root of its function or at a time it asks
      // for: handle it there and go on.
      for (;;) {
        const double target = std::min(t_out, next_event_stop());
        while (integrator_->advance_to(target))
          if (auto stopped = handle_events(integrator_->time(), times)) return *stopped;
        if (target >= t_out) break;
        if (auto stopped = handle_events(target, times)) return *stopped;
      }
    } catch (const SolverError& e) {
      return {Outcome::solver_failure, std::string("solver failure: ") + e.what() + "; the last good state is frame " +
                                           std::to_string(times.size() - 1) + " (t = " + std::to_string(times.back()) +
                                           ") in " + scenario_.output};
    }
    // Events due at the output time first, so that the frame holds the state the run goes on
    // from (a restart from it then continues as the run did).
    if (auto stopped = handle_events(t_out, times)) return *stopped;
    output(t_out);
    if (progress) progress({t_out, scenario_.t_end, statistics().steps});
    if (const std::string hit = surface_crossings(integrator_->state(), last_surfaces_); !hit.empty())
      return {Outcome::surfaces_intersect, "stopped: the surfaces intersect at t = " + std::to_string(t_out) + " (" + hit +
                                               "); that state is frame " + std::to_string(times.size() - 1) + " in " +
                                               scenario_.output};
    if (auto rest = at_rest(t_out)) return *rest;
  }
  return {Outcome::reached_end, "reached t_end = " + std::to_string(scenario_.t_end)};
}

}  // namespace activesurf
