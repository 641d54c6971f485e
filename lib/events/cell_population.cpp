#include "events/cell_population.hpp"

#include <array>
#include <set>

#include "geometry/limit_positions.hpp"
#include "geometry/surface_intersections.hpp"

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

std::vector<Tessellation> CellPopulation::limit_surfaces(const std::vector<double>& state) {
  std::vector<Tessellation> surfaces;
  for (int c = 0; c < system->num_cells(); ++c)
    surfaces.push_back(tessellator(c).tessellate(
        Eigen::Map<const Eigen::Matrix3Xd>(state.data() + system->first_dof(c), 3, system->cell(c).num_vertices())));
  return surfaces;
}

std::string CellPopulation::intersections(const std::vector<Tessellation>& surfaces) const {
  // Tessellation triangle t lies in control element t / 4; name each element pair once.
  std::set<std::array<int, 4>> pairs;
  for (const auto& h : find_surface_intersections(surfaces, 16))
    pairs.insert({h.cell_a, h.triangle_a / 4, h.cell_b, h.triangle_b / 4});
  std::string out;
  int shown = 0;
  for (const auto& [ca, ea, cb, eb] : pairs) {
    if (++shown > 3) return out + ", ...";
    out += (out.empty() ? "" : ", ") + std::string("cell ") + std::to_string(system->cell_id(ca)) + " element " +
           std::to_string(ea) + " with " + (ca == cb ? "itself" : "cell " + std::to_string(system->cell_id(cb))) +
           " element " + std::to_string(eb);
  }
  return out;
}

}  // namespace activesurf
