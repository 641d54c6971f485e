#include "events/cell_population.hpp"

#include "geometry/limit_positions.hpp"

namespace activesurf {

CellPopulation::CellPopulation(std::vector<CellSpec> founders_, std::unique_ptr<MechanicsSystem> system_,
                               std::vector<double> y_, std::map<CellId, CellSpec> specs_,
                               std::map<CellId, Eigen::Matrix3Xd> material_)
    : founders(std::move(founders_)),
      system(std::move(system_)),
      y(std::move(y_)),
      specs(std::move(specs_)),
      material(std::move(material_)) {
  for (int c = 0; c < system->num_cells(); ++c) note_id(system->cell_id(c));
}

const SphereCell& CellPopulation::founder_template(int founder) {
  auto found = templates_.find(founder);
  if (found == templates_.end()) {
    const CellSpec& spec = founders.at(founder);
    found = templates_.emplace(founder, make_sphere_cell(spec.level, 1.0, Eigen::Vector3d::Zero(), spec.parameters)).first;
  }
  return found->second;
}

const LimitTessellator& CellPopulation::tessellator(int c) {
  return tessellators_.try_emplace(system->cell_id(c), *system->cell(c).mesh).first->second;
}

const Eigen::SparseMatrix<double>& CellPopulation::limit_matrix(int c) {
  return limit_matrices_.try_emplace(system->cell_id(c), limit_position_matrix(*system->cell(c).mesh)).first->second;
}

void CellPopulation::forget_mesh(CellId id) {
  tessellators_.erase(id);
  limit_matrices_.erase(id);
}

Tessellation CellPopulation::limit_surface(int c, const std::vector<double>& state) {
  return tessellator(c).tessellate(
      Eigen::Map<const Eigen::Matrix3Xd>(state.data() + system->first_dof(c), 3, system->cell(c).num_vertices()));
}

std::vector<Tessellation> CellPopulation::limit_surfaces(const std::vector<double>& state) {
  std::vector<Tessellation> surfaces;
  for (int c = 0; c < system->num_cells(); ++c) surfaces.push_back(limit_surface(c, state));
  return surfaces;
}

std::string CellPopulation::describe(const std::set<ElementCrossing>& crossings) const {
  std::string out;
  int shown = 0;
  for (const auto& [ca, ea, cb, eb] : crossings) {
    if (++shown > 3) return out + ", ...";
    out += (out.empty() ? "" : ", ") + std::string("cell ") + std::to_string(system->cell_id(ca)) + " element " +
           std::to_string(ea) + " with " + (ca == cb ? "itself" : "cell " + std::to_string(system->cell_id(cb))) +
           " element " + std::to_string(eb);
  }
  return out;
}

std::string CellPopulation::intersections(const std::vector<Tessellation>& surfaces) const {
  return describe(crossing_elements(surfaces));
}

}  // namespace activesurf
