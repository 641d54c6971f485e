// The parts of the run loop that read cells from a trajectory file: the output topology of
// a cell, and the restart from a frame whose cells are not the scenario's (after divisions
// or remeshes).
#include <stdexcept>

#include "mesh/mesh_validation.hpp"
#include "simulation/simulation.hpp"

namespace activesurf {

TrajectoryWriter::CellTopology Simulation::topology(int c) {
  const MechanicsSystem& sys = *cells_.system;
  const CellId id = sys.cell_id(c);
  const LimitTessellator& surface = cells_.tessellator(c);
  TrajectoryWriter::CellTopology t{sys.cell(c).num_vertices(), {}, surface.num_points(), {}, id, cells_.lineage.at(id)};
  t.triangles = flat_triangles(sys.cell(c).mesh->triangles());
  t.surface_triangles = flat_triangles(surface.triangles());
  return t;
}

void Simulation::rebuild_from_frame(const TrajectoryFrame& f, const std::string& h5_path) {
  cells_ = CellPopulation(scenario_.cells, std::make_unique<MechanicsSystem>(adhesion_model(scenario_)), {}, {}, {});
  MechanicsSystem& sys = *cells_.system;
  for (const CellFrame& cf : f.cells) {
    const std::string cell = h5_path + ": cell " + std::to_string(cf.id);
    if (cf.lineage.founder < 0 || cf.lineage.founder >= static_cast<int>(scenario_.cells.size()))
      throw std::runtime_error(cell + " descends from scenario cell " + std::to_string(cf.lineage.founder) +
                               ", which the scenario does not have");
    const SphereCell& proto = cells_.founder_template(cf.lineage.founder);
    const CellSpec& spec = scenario_.cells[cf.lineage.founder];
    const bool founder_mesh = cf.triangles == flat_triangles(proto.model.mesh->triangles());
    // A cell on its founder's mesh shares it; a remeshed one (or a daughter built by
    // remeshing) gets its own mesh from the file, checked as any control mesh is.
    CellModel model = proto.model;
    if (!founder_mesh && !remeshes_cells())
      throw std::runtime_error(cell + " does not have the mesh of its founder in the scenario (level " +
                               std::to_string(spec.level) + "), and the scenario does not remesh");
    if (!founder_mesh) {
      if (cf.triangles.empty() || cf.positions.size() % 3 != 0)
        throw std::runtime_error(cell + " has no control mesh in the file");
      const int n = static_cast<int>(cf.positions.size() / 3);
      try {
        auto mesh = std::make_shared<const TriangleMesh>(n, triangles_from_flat(cf.triangles, n));
        validate_loop_patches(*mesh);
        model = make_cell_on_mesh(std::move(mesh), spec.parameters);
        model.pressure = proto.model.pressure;
      } catch (const std::exception& e) {
        throw std::runtime_error(cell + ": its control mesh is not a closed Loop mesh (" + e.what() + ")");
      }
    }
    set_target_volume(model.pressure, cf.lineage.birth_volume, cf.lineage.birth_time,
                      scenario_.growth.cycle_time_of(static_cast<std::uint64_t>(cf.id)));
    if (cf.positions.size() != 3 * std::size_t(model.num_vertices()))
      throw std::runtime_error(cell + " has " + std::to_string(cf.positions.size() / 3) + " control points for a mesh of " +
                               std::to_string(model.num_vertices()) + " vertices");
    // Not stored in the file: a restarted patterned cell reads its pattern on the mesh's own
    // sphere, or a remeshed one in the directions of its points from their centroid
    // (docs/output-format.md).
    const Eigen::Map<const Eigen::Matrix3Xd> X(cf.positions.data(), 3, model.num_vertices());
    cells_.material[cf.id] =
        founder_mesh ? proto.positions : Eigen::Matrix3Xd((X.colwise() - X.rowwise().mean()).colwise().normalized());
    if (!founder_mesh && !spec.parameters.tension_pattern.empty())
      model.tension = TensionTerm(*model.table, pattern_tension_at_points(spec, *model.table, cells_.material[cf.id]));
    cells_.y.insert(cells_.y.end(), cf.positions.begin(), cf.positions.end());
    if (model.has_pressure_dof()) cells_.y.push_back(cf.pressure);
    sys.add_cell(std::move(model), cf.id);
    cells_.specs[cf.id] = spec;
    cells_.lineage[cf.id] = cf.lineage;
    if (cf.remeshed_aspect > 0) cells_.remeshed_aspect[cf.id] = cf.remeshed_aspect;
    cells_.note_id(cf.id);
  }
  sys.update_contacts(cells_.y.data(), true);
  make_integrator();
}

}  // namespace activesurf
