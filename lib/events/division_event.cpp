#include "events/division_event.hpp"

#include <cstdio>

#include "events/cell_cycles.hpp"
#include "events/counter_random.hpp"
#include "events/division.hpp"
#include "events/material_points.hpp"
#include "geometry/surface_integrals.hpp"
#include "mesh/icosphere.hpp"

namespace activesurf {
namespace {

CellCycles cycles_of(const GrowthSpec& growth, const CellPopulation& cells) {
  CellCycles cycles(growth);
  for (int c = 0; c < cells.system->num_cells(); ++c) {
    const CellId id = cells.system->cell_id(c);
    cycles.add(id, cells.lineage.at(id).birth_time);
  }
  return cycles;
}

}  // namespace

std::string DivisionRecord::describe() const {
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

double DivisionEvent::next_stop(const CellPopulation& cells) const { return cycles_of(growth_, cells).next_division(); }

std::optional<EventOutcome> DivisionEvent::apply(double t, CellPopulation& cells) {
  const CellCycles cycles = cycles_of(growth_, cells);
  const std::vector<CellId> mothers = cycles.due(t);
  if (mothers.empty()) return std::nullopt;
  MechanicsSystem& sys = *cells.system;
  const std::vector<double>& y = cells.y;
  // Every cell's unknowns by id, to be laid out again after the change.
  std::map<CellId, std::vector<double>> unknowns;
  for (int c = 0; c < sys.num_cells(); ++c)
    unknowns[sys.cell_id(c)].assign(y.begin() + sys.first_dof(c), y.begin() + sys.first_dof(c) + sys.cell(c).num_dofs());
  struct Daughter {
    CellId id;
    CellModel model;
    Eigen::Matrix3Xd positions, material;
  };
  // Each mother's cut by whoever computes her work (CellWork): the plane's normal, her volume,
  // the section's area, then each daughter's control points and material coordinates.
  const auto cuts = compute_each(*cells.work, mothers, [&](CellId mother) {
    const int c = sys.index_of(mother);
    const CellModel& m = sys.cell(c);
    const CellSpec& spec = cells.founders.at(cells.lineage.at(mother).founder);
    const Eigen::Map<const Eigen::Matrix3Xd> X(y.data() + sys.first_dof(c), 3, m.num_vertices());
    const Tessellation surface = cells.tessellator(c).tessellate(X);
    Eigen::Vector3d normal;
    if (growth_.plane) {
      normal = *growth_.plane;
    } else {
      const auto u = counter_unit_vector(growth_.seed, static_cast<std::uint64_t>(mother), RandomStream::division_plane);
      normal = Eigen::Vector3d(u[0], u[1], u[2]);
      if (growth_.longest_axis) normal = hertwig_normal(surface, normal);
    }
    const DivisionShapes shapes = divide_shape(surface, normal, growth_.separation, make_icosphere(spec.level));
    std::vector<double> cut = {normal.x(), normal.y(), normal.z(), measure_surface(*m.table, X).volume,
                               shapes.cross_section};
    // A patterned mother's daughters carry the material points nearest theirs; an unpatterned
    // daughter's are her founder's icosphere, which every process has: not shipped.
    const bool patterned = !spec.parameters.tension_pattern.empty();
    const Tessellation material = patterned ? cells.tessellator(c).tessellate(cells.material.at(mother)) : Tessellation{};
    for (const Eigen::Matrix3Xd& points : shapes.daughters) {
      cut.insert(cut.end(), points.data(), points.data() + points.size());
      if (!patterned) continue;
      const Eigen::Matrix3Xd at = nearest_material(surface, material, points);
      cut.insert(cut.end(), at.data(), at.data() + at.size());
    }
    return cut;
  });
  std::vector<Daughter> born;
  DivisionRecord record{t, {}};
  for (const CellId mother : mothers) {
    const std::vector<double>& cut = cuts.at(mother);
    const CellLineage parent = cells.lineage.at(mother);
    const CellSpec& spec = cells.founders.at(parent.founder);
    const SphereCell& proto = cells.founder_template(parent.founder);
    const long n = proto.positions.cols();
    const bool patterned = !spec.parameters.tension_pattern.empty();
    const long per_daughter = (patterned ? 6 : 3) * n;
    DivisionRecord::Division division{mother, {}, Eigen::Vector3d(cut[0], cut[1], cut[2]), cut[3], cut[4], {}};
    for (int k = 0; k < 2; ++k) {
      const double* points = cut.data() + 5 + k * per_daughter;
      Daughter d{cells.new_id(), proto.model, Eigen::Map<const Eigen::Matrix3Xd>(points, 3, n),
                 patterned ? Eigen::Matrix3Xd(Eigen::Map<const Eigen::Matrix3Xd>(points + 3 * n, 3, n)) : proto.positions};
      // V0 = the volume at birth, growing from there (set_target_volume).
      const double volume = measure_surface(*d.model.table, d.positions).volume;
      set_target_volume(d.model.pressure, volume, t, cycles.cycle_time(d.id));
      if (patterned)
        d.model.tension = TensionTerm(*d.model.table, pattern_tension_at_points(spec, *d.model.table, d.material));
      cells.lineage[d.id] = CellLineage{mother, t, parent.generation + 1, parent.founder, volume};
      division.daughters[k] = d.id;
      division.daughter_volumes[k] = volume;
      born.push_back(std::move(d));
    }
    record.divisions.push_back(division);
  }
  for (const CellId mother : mothers) {
    sys.remove_cell(mother);
    cells.forget_mesh(mother);
    cells.specs.erase(mother);
    cells.material.erase(mother);
    unknowns.erase(mother);
  }
  for (Daughter& d : born) {
    std::vector<double> u(d.positions.data(), d.positions.data() + d.positions.size());
    if (d.model.has_pressure_dof()) u.push_back(0.0);  // the consistent start finds it
    unknowns[d.id] = std::move(u);
    cells.specs[d.id] = cells.founders.at(cells.lineage.at(d.id).founder);
    cells.material[d.id] = d.material;
    sys.add_cell(std::move(d.model), d.id);
  }
  cells.y.clear();
  for (int c = 0; c < sys.num_cells(); ++c) {
    const auto& u = unknowns.at(sys.cell_id(c));
    cells.y.insert(cells.y.end(), u.begin(), u.end());
  }
  records_.push_back(record);
  EventOutcome outcome{record.describe(), ""};
  // A daughter must not start inside a neighbour (or her sister).
  if (const std::string hit = cells.intersections(cells.y); !hit.empty())
    outcome.stop = "after the " + outcome.description + " the surfaces intersect (" + hit + ")";
  return outcome;
}

}  // namespace activesurf
