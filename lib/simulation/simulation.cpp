#include "simulation/simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>

#include "geometry/limit_positions.hpp"
#include "geometry/remesh.hpp"
#include "geometry/shape_speed.hpp"
#include "geometry/surface_integrals.hpp"
#include "geometry/surface_intersections.hpp"
#include "mesh/mesh_quality.hpp"
#include "parallel/distributed_euler.hpp"
#include "parallel/distributed_ida.hpp"
#include "parallel/replicated_state_integrator.hpp"
#include "simulation/xdmf_writer.hpp"
#include "subdivision/quadrature.hpp"

namespace activesurf {

Simulation::Simulation(Scenario scenario)
    : scenario_(std::move(scenario)), built_(build_system(scenario_)), cycles_(scenario_.growth) {
  make_integrator();
  const MechanicsSystem& sys = *built_.system;
  // The scenario's cells are the founders, born at 0.
  for (int c = 0; c < sys.num_cells(); ++c) {
    const CellId id = sys.cell_id(c);
    lineage_[id] = CellLineage{-1, 0.0, 0, static_cast<int>(id), sys.cell(c).pressure.V0(0)};
    cycles_.add(id, 0.0);
    next_cell_id_ = std::max(next_cell_id_, id + 1);
  }
  // The interaction double sum resolves the potential only if its points lie closer than l
  // (docs/user-guide.md): estimate their spacing as sqrt(area / points).
  if (scenario_.adhesion_depth > 0)
    for (int c = 0; c < sys.num_cells(); ++c) {
      const double points = static_cast<double>(sys.cell(c).table->num_elements()) *
                            triangle_rule(scenario_.adhesion_quadrature_points).size() *
                            std::pow(4.0, scenario_.adhesion_quadrature_subdivisions);
      const double spacing = std::sqrt(sys.area(c, built_.y0.data()) / points);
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

void Simulation::make_integrator() {
  if (comm_ != MPI_COMM_NULL) {
    ReplicatedStateIntegrator::Factory make;
    if (scenario_.method == "ida")
      make = [o = scenario_.ida](DistributedSystem& d) { return std::make_unique<DistributedIdaIntegrator>(d, o); };
    else
      make = [o = scenario_.euler](DistributedSystem& d) { return std::make_unique<DistributedEuler>(d, o); };
    integrator_ = std::make_unique<ReplicatedStateIntegrator>(comm_, *built_.system, std::move(make));
  } else if (scenario_.method == "ida")
    integrator_ = std::make_unique<IdaIntegrator>(*built_.system, scenario_.ida);
  else
    integrator_ = std::make_unique<SemiImplicitEuler>(*built_.system, scenario_.euler);
  set_event_functions();
}

void Simulation::distribute_over(MPI_Comm comm) {
  comm_ = comm;
  MPI_Comm_rank(comm_, &rank_);
  make_integrator();
}

int Simulation::repartitions() const {
  const auto* replicated = dynamic_cast<const ReplicatedStateIntegrator*>(integrator_.get());
  return replicated ? replicated->repartitions() : 0;
}

bool Simulation::failed_anywhere(bool ok) const {
  if (comm_ == MPI_COMM_NULL) return !ok;
  int failed = ok ? 0 : 1;
  MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MAX, comm_);
  return failed != 0;
}

double Simulation::worst_mesh_quality(const double* y) const {
  const MechanicsSystem& s = *built_.system;
  double worst = 0;
  for (int c = 0; c < s.num_cells(); ++c) {
    const Eigen::Map<const Eigen::Matrix3Xd> X(y + s.first_dof(c), 3, s.cell(c).num_vertices());
    worst = std::max(worst, mesh_quality(*s.cell(c).mesh, X).max_I);
  }
  return worst;
}

double Simulation::worst_aspect_ratio_of_cells(const double* y) const {
  const MechanicsSystem& s = *built_.system;
  double worst = 0;
  for (int c = 0; c < s.num_cells(); ++c)
    worst = std::max(worst, worst_aspect_ratio(*s.cell(c).mesh, Eigen::Map<const Eigen::Matrix3Xd>(
                                                                    y + s.first_dof(c), 3, s.cell(c).num_vertices())));
  return worst;
}

// Event functions, falling through zero: threshold - the worst I_e over all cells (a triangle
// became too distorted), the same for the worst aspect ratio (remeshing), and the contact-list
// margin; IDA root finding locates the times. All read the current cells of the system,
// whatever they are.
void Simulation::set_event_functions() {
  std::vector<Integrator::EventFunction> g;
  if (scenario_.reparametrisation_threshold > 0)
    g.push_back([this](const double* y) { return scenario_.reparametrisation_threshold - worst_mesh_quality(y); });
  if (scenario_.remesh_aspect_ratio > 0)
    g.push_back([this](const double* y) { return scenario_.remesh_aspect_ratio - worst_aspect_ratio_of_cells(y); });
  if (scenario_.adhesion_depth > 0)
    g.push_back([this](const double* y) { return built_.system->contact_margin(y); });
  integrator_->set_event_functions(std::move(g));
}

void Simulation::restart_from(const std::string& h5_path, int frame) {
  const TrajectoryFrame f = read_trajectory_frame(h5_path, frame);
  const MechanicsSystem& sys = *built_.system;
  bool founders = static_cast<int>(f.cells.size()) == sys.num_cells();
  for (std::size_t c = 0; founders && c < f.cells.size(); ++c) founders = f.cells[c].id == sys.cell_id(static_cast<int>(c));
  // The scenario's cells, but some on a mesh of their own (remeshed): rebuilt from the file
  // when the scenario remeshes (otherwise a mesh that is not the scenario's is refused below).
  bool own_meshes = false;
  for (std::size_t c = 0; founders && c < f.cells.size(); ++c)
    own_meshes = own_meshes || f.cells[c].triangles != flat_triangles(sys.cell(static_cast<int>(c)).mesh->triangles());
  if ((!founders && cycles_.dividing()) || (founders && own_meshes && remeshes_cells())) {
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
      std::copy(f.cells[c].positions.begin(), f.cells[c].positions.end(), built_.y0.begin() + sys.first_dof(c));
      if (sys.pressure_dof(c) >= 0) built_.y0[sys.pressure_dof(c)] = f.cells[c].pressure;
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

double Simulation::shape_speed(const std::vector<double>& y, const std::vector<double>& yp) {
  const MechanicsSystem& sys = *built_.system;
  double fastest = 0;
  for (int c = 0; c < sys.num_cells(); ++c) {
    const TriangleMesh& mesh = *sys.cell(c).mesh;
    const auto& limit = limit_matrices_.try_emplace(sys.cell_id(c), limit_position_matrix(mesh)).first->second;
    const int n = sys.cell(c).num_vertices(), off = sys.first_dof(c);
    fastest = std::max(fastest, activesurf::shape_speed(mesh, limit, Eigen::Map<const Eigen::Matrix3Xd>(y.data() + off, 3, n),
                                                        Eigen::Map<const Eigen::Matrix3Xd>(yp.data() + off, 3, n)));
  }
  return fastest;
}

const LimitTessellator& Simulation::tessellator(int c) {
  const MechanicsSystem& sys = *built_.system;
  return tessellators_.try_emplace(sys.cell_id(c), *sys.cell(c).mesh).first->second;
}

std::vector<Tessellation> Simulation::limit_surfaces(const std::vector<double>& y) {
  const MechanicsSystem& sys = *built_.system;
  std::vector<Tessellation> surfaces;
  for (int c = 0; c < sys.num_cells(); ++c)
    surfaces.push_back(tessellator(c).tessellate(
        Eigen::Map<const Eigen::Matrix3Xd>(y.data() + sys.first_dof(c), 3, sys.cell(c).num_vertices())));
  return surfaces;
}

TrajectoryFrame Simulation::frame_at(double t, const std::vector<double>& y, const std::vector<double>& yp,
                                     const std::vector<Tessellation>& surfaces) {
  const MechanicsSystem& sys = *built_.system;
  TrajectoryFrame f;
  f.time = t;
  const std::vector<double> shares = sys.adhesion_energy_shares(y.data()), contact = sys.contact_areas(y.data());
  for (int c = 0; c < sys.num_cells(); ++c) {
    const int off = sys.first_dof(c), n = sys.cell(c).num_vertices();
    CellFrame cf;
    cf.id = sys.cell_id(c);
    cf.positions.assign(y.begin() + off, y.begin() + off + 3 * n);
    cf.velocities.assign(yp.begin() + off, yp.begin() + off + 3 * n);
    cf.pressure = sys.pressure_dof(c) >= 0 ? y[sys.pressure_dof(c)] : sys.cell(c).pressure.imposed;
    cf.volume = sys.volume(c, y.data());
    cf.area = sys.area(c, y.data());
    cf.energy = sys.energy(c, y.data());
    cf.adhesion_energy = shares[c];
    cf.contact_area = contact[c];
    // The tessellation is linear in the control points: applied to the velocities it gives
    // the velocities of the same limit points.
    const Tessellation rate = tessellator(c).tessellate(Eigen::Map<const Eigen::Matrix3Xd>(yp.data() + off, 3, n));
    for (const auto& p : surfaces[c].vertices) cf.surface_positions.insert(cf.surface_positions.end(), p.data(), p.data() + 3);
    for (const auto& v : rate.vertices) cf.surface_velocities.insert(cf.surface_velocities.end(), v.data(), v.data() + 3);
    f.cells.push_back(std::move(cf));
  }
  return f;
}

std::string ReparametrisationEvent::describe() const {
  std::string out = "reparametrisation at t = " + std::to_string(time) + ":";
  for (const Cell& c : cells) {
    char buf[320];
    std::snprintf(buf, sizeof buf, " cell %ld max I %.2f -> %.2f in %d steps (volume %+.1e, area %+.1e)%s",
                  static_cast<long>(c.id), c.max_I_before, c.max_I_after, c.iterations, c.volume_change,
                  c.area_change, c.accepted ? "" : " REJECTED: shape changed by more than 1e-3, mesh kept");
    out += buf;
  }
  return out;
}

std::optional<ReparametrisationEvent> Simulation::maybe_reparametrise(double t) {
  const double threshold = scenario_.reparametrisation_threshold, period = scenario_.reparametrisation_period;
  if (threshold <= 0 && period <= 0) return std::nullopt;
  MechanicsSystem& sys = *built_.system;
  std::vector<double> y = integrator_->state();
  // At a located event the worst I_e equals the threshold to IDA's root tolerance.
  const bool due = (period > 0 && t - last_reparametrisation_ >= period - 1e-12) ||
                   (threshold > 0 && worst_mesh_quality(y.data()) > threshold * (1 - 1e-6));
  if (!due) return std::nullopt;
  ReparametrisationEvent event{t, {}};
  for (int c = 0; c < sys.num_cells(); ++c) {
    const CellModel& m = sys.cell(c);
    const CellId id = sys.cell_id(c);
    Eigen::Map<Eigen::Matrix3Xd> X(y.data() + sys.first_dof(c), 3, m.num_vertices());
    Eigen::Matrix3Xd moved = X, material = built_.material.at(id);
    const auto before = measure_surface(*m.table, moved);
    const ReparametrisationReport r = reparametrise(*m.mesh, *m.table, moved, scenario_.reparametrisation, &material);
    const auto after = measure_surface(*m.table, moved);
    const double dV = after.volume / before.volume - 1, dA = after.area / before.area - 1;
    // A reparametrisation must not change the shape: refuse one that visibly does.
    const bool accepted = std::abs(dV) <= 1e-3 && std::abs(dA) <= 1e-3 && r.energy_after < r.energy_before;
    event.cells.push_back({id, r.max_I_before, r.max_I_after, r.iterations, dV, dA, accepted});
    if (!accepted) continue;
    X = moved;
    built_.material[id] = material;
    sys.set_tension(c, pattern_tension_at_points(built_.specs.at(id), *m.table, material));
  }
  // The state changed without changing size: restart IDA (IDAReInit + IDACalcIC).
  integrator_->initialize(t, y);
  last_reparametrisation_ = t;
  return event;
}

void Simulation::handle_events(double t) {
  // A new contact list changes the residual by nothing (pairs enter and leave beyond the
  // cut-off) and the pattern perhaps: the integrators rebuild their linear solver and go on.
  built_.system->update_contacts(integrator_->state().data());
  if (auto event = maybe_reparametrise(t)) events_.push_back(std::move(*event));
  // Where reparametrisation could not restore a mesh (or none is configured), a new one.
  if (auto event = maybe_remesh(t)) remeshes_.push_back(std::move(*event));
}

std::string Simulation::intersections(const std::vector<Tessellation>& surfaces) const {
  const MechanicsSystem& sys = *built_.system;
  // Tessellation triangle t lies in control element t / 4; name each element pair once.
  std::set<std::array<int, 4>> pairs;
  for (const auto& h : find_surface_intersections(surfaces, 16))
    pairs.insert({h.cell_a, h.triangle_a / 4, h.cell_b, h.triangle_b / 4});
  std::string out;
  int shown = 0;
  for (const auto& [ca, ea, cb, eb] : pairs) {
    if (++shown > 3) return out + ", ...";
    out += (out.empty() ? "" : ", ") + std::string("cell ") + std::to_string(sys.cell_id(ca)) + " element " +
           std::to_string(ea) + " with " + (ca == cb ? "itself" : "cell " + std::to_string(sys.cell_id(cb))) +
           " element " + std::to_string(eb);
  }
  return out;
}

Simulation::Outcome Simulation::run(const std::function<void(const Progress&)>& progress) {
  const MechanicsSystem& sys = *built_.system;
  const std::vector<Tessellation> initial = limit_surfaces(built_.y0);
  if (const std::string hit = intersections(initial); !hit.empty())
    return {Outcome::surfaces_intersect, "the initial surfaces intersect (" + hit + "): move the cells apart"};
  // Consistent initial conditions first: a state IDA cannot start from leaves no empty file.
  built_.system->update_contacts(built_.y0.data(), true);
  try {
    integrator_->initialize(t0_, built_.y0);
  } catch (const SolverError& e) {
    return {Outcome::solver_failure, std::string("cannot start the integration: ") + e.what() + "; nothing was written"};
  }
  last_reparametrisation_ = t0_;
  std::vector<TrajectoryWriter::CellTopology> topo;
  for (int c = 0; c < sys.num_cells(); ++c) topo.push_back(topology(c, initial[c]));
  const std::vector<std::pair<std::string, std::string>> metadata = {
      {"configuration", scenario_.resolved},
      {"code", "activesurf " ACTIVESURF_VERSION},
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
    last_surfaces_ = limit_surfaces(integrator_->state());
    if (writer) {
      try {
        // Cells born (divisions) or remeshed since the last frame get their groups first.
        std::vector<TrajectoryWriter::CellTopology> living;
        for (int c = 0; c < sys.num_cells(); ++c) living.push_back(topology(c, last_surfaces_[c]));
        writer->prepare(living);
        writer->append(frame_at(t, integrator_->state(), integrator_->state_derivative(), last_surfaces_), stats_row());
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
      // An event stops the integrator early: handle it there and go on. Divisions are stop
      // times: integrate to the next one, divide, go on.
      for (;;) {
        const double t_division = cycles_.next_division();
        const double target = std::min(t_out, t_division);
        while (integrator_->advance_to(target)) handle_events(integrator_->time());
        if (t_division > t_out) break;
        if (auto failed = divide(t_division, times)) return *failed;
        if (t_division >= t_out) break;
      }
    } catch (const SolverError& e) {
      return {Outcome::solver_failure, std::string("solver failure: ") + e.what() + "; the last good state is frame " +
                                           std::to_string(times.size() - 1) + " (t = " + std::to_string(times.back()) +
                                           ") in " + scenario_.output};
    }
    // Events due at the output time first, so that the frame holds the state the run goes on
    // from (a restart from it then continues as the run did).
    handle_events(t_out);
    output(t_out);
    if (progress) progress({t_out, scenario_.t_end, statistics().steps});
    if (const std::string hit = intersections(last_surfaces_); !hit.empty())
      return {Outcome::surfaces_intersect, "stopped: the surfaces intersect at t = " + std::to_string(t_out) + " (" + hit +
                                               "); that state is frame " + std::to_string(times.size() - 1) + " in " +
                                               scenario_.output};
    if (scenario_.equilibrium_speed > 0) {
      const double speed = shape_speed(integrator_->state(), integrator_->state_derivative());
      if (speed < scenario_.equilibrium_speed) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "equilibrium at t = %g (shape speed %.3g < %.3g)", t_out, speed,
                      scenario_.equilibrium_speed);
        return {Outcome::equilibrium, buf};
      }
    }
  }
  return {Outcome::reached_end, "reached t_end = " + std::to_string(scenario_.t_end)};
}

}  // namespace activesurf
