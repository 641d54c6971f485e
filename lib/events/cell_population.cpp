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

std::set<ElementCrossing> CellPopulation::crossings(const std::vector<double>& state, std::vector<Tessellation>* surfaces,
                                                   std::size_t max_reported) {
  const int n = system->num_cells();
  std::vector<Tessellation> made;
  if (!surfaces) surfaces = &made;
  surfaces->resize(n);
  std::vector<Eigen::Vector3d> lo(n), hi(n);
  std::vector<char> mine(n, 0), near(n, 0);
  for (int c = 0; c < n; ++c) {
    const Eigen::Map<const Eigen::Matrix3Xd> X(state.data() + system->first_dof(c), 3, system->cell(c).num_vertices());
    lo[c] = X.rowwise().minCoeff();
    hi[c] = X.rowwise().maxCoeff();
    mine[c] = near[c] = work->computes(system->cell_id(c));
  }
  for (int b = 0; b < n; ++b)
    for (int a = 0; a < n && !near[b]; ++a)
      if (mine[a] && (lo[a].array() <= hi[b].array()).all() && (lo[b].array() <= hi[a].array()).all()) near[b] = 1;
  for (int c = 0; c < n; ++c)
    if (near[c] && (*surfaces)[c].triangles.empty()) (*surfaces)[c] = limit_surface(c, state);
  // Each crossing travels under the id of the first of its cells that this process computes.
  std::map<CellId, std::vector<double>> found;
  for (const ElementCrossing& p : crossing_elements(*surfaces, max_reported, mine)) {
    std::vector<double>& of = found[system->cell_id(mine[p[0]] ? p[0] : p[2])];
    of.insert(of.end(), p.begin(), p.end());
  }
  std::vector<CellId> ids;
  for (int c = 0; c < n; ++c) ids.push_back(system->cell_id(c));
  std::set<ElementCrossing> out;
  for (const auto& [id, numbers] : compute_each(*work, ids, [&](CellId id) { return found[id]; }))
    for (std::size_t k = 0; k + 3 < numbers.size(); k += 4)
      out.insert({int(numbers[k]), int(numbers[k + 1]), int(numbers[k + 2]), int(numbers[k + 3])});
  return out;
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

}  // namespace activesurf
