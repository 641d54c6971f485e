// The parts of the run loop that change which cells exist: division events (paper Sec. 3.4)
// and the restart from a frame whose cells are not the scenario's.
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "events/division.hpp"
#include "geometry/surface_integrals.hpp"
#include "mesh/mesh_validation.hpp"
#include "simulation/counter_random.hpp"
#include "simulation/material_points.hpp"
#include "simulation/simulation.hpp"

namespace activesurf {
std::string DivisionEvent::describe() const {
  std::string out = "division at t = " + std::to_string(time) + ":";
  for (const Division& d : divisions) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  " cell %ld -> %ld + %ld (plane normal %.3f %.3f %.3f; volumes %.4g -> %.4g + %.4g, section %.4g)",
                  static_cast<long>(d.mother), static_cast<long>(d.daughters[0]), static_cast<long>(d.daughters[1]),
                  d.normal.x(), d.normal.y(), d.normal.z(), d.mother_volume, d.daughter_volumes[0],
                  d.daughter_volumes[1], d.cross_section);
    out += buf;
  }
  return out;
}

const SphereCell& Simulation::cell_template(int founder) {
  auto found = templates_.find(founder);
  if (found == templates_.end()) {
    const CellSpec& spec = scenario_.cells.at(founder);
    found = templates_.emplace(founder, make_sphere_cell(spec.level, 1.0, Eigen::Vector3d::Zero(), spec.parameters)).first;
  }
  return found->second;
}

std::vector<int> flat_triangles(const std::vector<Triangle>& triangles) {
  std::vector<int> out;
  out.reserve(3 * triangles.size());
  for (const Triangle& t : triangles) out.insert(out.end(), t.begin(), t.end());
  return out;
}

TrajectoryWriter::CellTopology Simulation::topology(int c, const Tessellation& surface) const {
  const MechanicsSystem& sys = *built_.system;
  const CellId id = sys.cell_id(c);
  TrajectoryWriter::CellTopology t{sys.cell(c).num_vertices(), {}, static_cast<int>(surface.vertices.size()), {}, id,
                                   lineage_.at(id)};
  t.triangles = flat_triangles(sys.cell(c).mesh->triangles());
  t.surface_triangles = flat_triangles(surface.triangles);
  return t;
}

std::optional<Simulation::Outcome> Simulation::divide(double t, const std::vector<double>& times) {
  const std::vector<CellId> mothers = cycles_.due(t);
  if (mothers.empty()) return std::nullopt;
  MechanicsSystem& sys = *built_.system;
  const std::vector<double> y = integrator_->state();
  // Every cell's unknowns by id, to be laid out again after the change.
  std::map<CellId, std::vector<double>> unknowns;
  for (int c = 0; c < sys.num_cells(); ++c)
    unknowns[sys.cell_id(c)].assign(y.begin() + sys.first_dof(c), y.begin() + sys.first_dof(c) + sys.cell(c).num_dofs());
  struct Daughter {
    CellId id;
    CellModel model;
    Eigen::Matrix3Xd positions, material;
  };
  std::vector<Daughter> born;
  DivisionEvent event{t, {}};
  const GrowthSpec& growth = scenario_.growth;
  for (const CellId mother : mothers) {
    const int c = sys.index_of(mother);
    const CellModel& m = sys.cell(c);
    const CellLineage& parent = lineage_.at(mother);
    const CellSpec& spec = scenario_.cells.at(parent.founder);
    const Eigen::Map<const Eigen::Matrix3Xd> X(y.data() + sys.first_dof(c), 3, m.num_vertices());
    const Tessellation surface = tessellator(c).tessellate(X);
    Eigen::Vector3d normal;
    if (growth.plane) {
      normal = *growth.plane;
    } else {
      const auto u = counter_unit_vector(growth.seed, static_cast<std::uint64_t>(mother), RandomStream::division_plane);
      normal = Eigen::Vector3d(u[0], u[1], u[2]);
      if (growth.longest_axis) normal = hertwig_normal(surface, normal);
    }
    const ControlMesh ico = make_icosphere(spec.level);
    const DivisionShapes shapes = divide_shape(surface, normal, growth.separation, ico);
    DivisionEvent::Division record{mother, {}, normal, measure_surface(*m.table, X).volume, shapes.cross_section, {}};
    const bool patterned = !spec.parameters.tension_pattern.empty();
    const Tessellation material = patterned ? tessellator(c).tessellate(built_.material.at(mother)) : Tessellation{};
    for (int k = 0; k < 2; ++k) {
      const SphereCell& proto = cell_template(parent.founder);
      Daughter d{next_cell_id_++, proto.model, shapes.daughters[k],
                 patterned ? nearest_material(surface, material, shapes.daughters[k]) : proto.positions};
      // V0 = the volume at birth, growing from there (set_target_volume).
      const double volume = measure_surface(*d.model.table, d.positions).volume;
      set_target_volume(d.model.pressure, volume, t, cycles_.cycle_time(d.id));
      if (patterned) d.model.tension = TensionTerm(*d.model.table, pattern_tension_at_points(spec, *d.model.table, d.material));
      lineage_[d.id] = CellLineage{mother, t, parent.generation + 1, parent.founder, volume};
      record.daughters[k] = d.id;
      record.daughter_volumes[k] = volume;
      born.push_back(std::move(d));
    }
    event.divisions.push_back(record);
  }
  for (const CellId mother : mothers) {
    sys.remove_cell(mother);
    cycles_.remove(mother);
    unknowns.erase(mother);
  }
  for (Daughter& d : born) {
    std::vector<double> u(d.positions.data(), d.positions.data() + d.positions.size());
    if (d.model.has_pressure_dof()) u.push_back(0.0);  // the instantaneous flow finds it
    unknowns[d.id] = std::move(u);
    built_.specs[d.id] = scenario_.cells.at(lineage_.at(d.id).founder);
    built_.material[d.id] = d.material;
    sys.add_cell(std::move(d.model), d.id);
    cycles_.add(d.id, t);
  }
  std::vector<double> next;
  for (int c = 0; c < sys.num_cells(); ++c) {
    const auto& u = unknowns.at(sys.cell_id(c));
    next.insert(next.end(), u.begin(), u.end());
  }
  divisions_.push_back(event);
  // A daughter must not start inside a neighbour (or her sister): the run stops, saying so.
  if (const std::string hit = intersections(limit_surfaces(next)); !hit.empty())
    return Outcome{Outcome::surfaces_intersect,
                   "stopped: after the " + event.describe() + " the surfaces intersect (" + hit +
                       "); the last state before it is frame " + std::to_string(times.size() - 1) + " (t = " +
                       std::to_string(times.back()) + ") in " + scenario_.output};
  sys.update_contacts(next.data(), true);
  integrator_->initialize(t, next);
  return std::nullopt;
}

void Simulation::rebuild_from_frame(const TrajectoryFrame& f, const std::string& h5_path) {
  built_.system = std::make_unique<MechanicsSystem>(adhesion_model(scenario_));
  built_.y0.clear();
  built_.specs.clear();
  built_.material.clear();
  lineage_.clear();
  cycles_ = CellCycles(scenario_.growth);
  tessellators_.clear();
  limit_matrices_.clear();
  next_cell_id_ = 0;
  MechanicsSystem& sys = *built_.system;
  for (const CellFrame& cf : f.cells) {
    const std::string cell = h5_path + ": cell " + std::to_string(cf.id);
    if (cf.lineage.founder < 0 || cf.lineage.founder >= static_cast<int>(scenario_.cells.size()))
      throw std::runtime_error(cell + " descends from scenario cell " + std::to_string(cf.lineage.founder) +
                               ", which the scenario does not have");
    const SphereCell& proto = cell_template(cf.lineage.founder);
    const CellSpec& spec = scenario_.cells[cf.lineage.founder];
    const bool founder_mesh = cf.triangles == flat_triangles(proto.model.mesh->triangles());
    // A cell on its founder's mesh shares it; a remeshed one (or a daughter built by
    // remeshing) gets its own mesh from the file, checked as any control mesh is.
    CellModel model = proto.model;
    if (!founder_mesh && !remeshes_cells())
      throw std::runtime_error(cell + " does not have the mesh of its founder in the scenario (level " +
                               std::to_string(spec.level) + "), and the scenario does not remesh");
    if (!founder_mesh) {
      if (cf.triangles.empty() || cf.triangles.size() % 3 != 0 || cf.positions.size() % 3 != 0)
        throw std::runtime_error(cell + " has no control mesh in the file");
      const int n = static_cast<int>(cf.positions.size() / 3);
      std::vector<Triangle> triangles(cf.triangles.size() / 3);
      for (std::size_t k = 0; k < triangles.size(); ++k)
        for (int j = 0; j < 3; ++j) {
          const int v = cf.triangles[3 * k + j];
          if (v < 0 || v >= n) throw std::runtime_error(cell + ": a control triangle names vertex " + std::to_string(v) +
                                                        " of " + std::to_string(n));
          triangles[k][j] = v;
        }
      try {
        validate_closed_manifold(n, triangles);
        auto mesh = std::make_shared<const TriangleMesh>(n, std::move(triangles));
        validate_loop_patches(*mesh);
        model = make_cell_on_mesh(std::move(mesh), spec.parameters);
        model.pressure = proto.model.pressure;
      } catch (const std::exception& e) {
        throw std::runtime_error(cell + ": its control mesh is not a closed Loop mesh (" + e.what() + ")");
      }
    }
    set_target_volume(model.pressure, cf.lineage.birth_volume, cf.lineage.birth_time, cycles_.cycle_time(cf.id));
    if (cf.positions.size() != 3 * std::size_t(model.num_vertices()))
      throw std::runtime_error(cell + " has " + std::to_string(cf.positions.size() / 3) + " control points for a mesh of " +
                               std::to_string(model.num_vertices()) + " vertices");
    // Not stored in the file: a restarted patterned cell reads its pattern on the mesh's own
    // sphere, or a remeshed one in the directions of its points from their centroid
    // (docs/output-format.md).
    const Eigen::Map<const Eigen::Matrix3Xd> X(cf.positions.data(), 3, model.num_vertices());
    built_.material[cf.id] =
        founder_mesh ? proto.positions : Eigen::Matrix3Xd((X.colwise() - X.rowwise().mean()).colwise().normalized());
    if (!founder_mesh && !spec.parameters.tension_pattern.empty())
      model.tension = TensionTerm(*model.table, pattern_tension_at_points(spec, *model.table, built_.material[cf.id]));
    built_.y0.insert(built_.y0.end(), cf.positions.begin(), cf.positions.end());
    if (model.has_pressure_dof()) built_.y0.push_back(cf.pressure);
    sys.add_cell(std::move(model), cf.id);
    built_.specs[cf.id] = spec;
    lineage_[cf.id] = cf.lineage;
    cycles_.add(cf.id, cf.lineage.birth_time);
    next_cell_id_ = std::max(next_cell_id_, cf.id + 1);
  }
  sys.update_contacts(built_.y0.data(), true);
  make_integrator();
}

}  // namespace activesurf
