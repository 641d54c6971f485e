#include "events/reparametrisation_event.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry/surface_integrals.hpp"
#include "mesh/mesh_quality.hpp"

namespace activesurf {

std::string ReparametrisationRecord::describe() const {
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

CellEventFunction ReparametrisationEvent::quality_function(const MechanicsSystem* system) const {
  return {threshold_, cell_measure(system, [](const TriangleMesh& mesh, const auto& X) { return mesh_quality(mesh, X).max_I; })};
}

std::vector<Event::RootFunction> ReparametrisationEvent::root_functions(const CellPopulation& cells) {
  if (threshold_ <= 0) return {};
  return {quality_function(cells.system.get())};
}

std::optional<EventOutcome> ReparametrisationEvent::apply(double t, CellPopulation& cells) {
  if (threshold_ <= 0 && period_ <= 0) return std::nullopt;
  MechanicsSystem& sys = *cells.system;
  // At a located event the worst I_e equals the threshold to IDA's root tolerance.
  const bool due = (period_ > 0 && t - last_ >= period_ - 1e-12) ||
                   (threshold_ > 0 && on_whole_state(sys, quality_function(&sys))(cells.y.data()) < threshold_ * 1e-6);
  if (!due) return std::nullopt;
  // Each cell's new points by whoever computes them (CellWork): its record's numbers
  // (I before, after, iterations, volume and area change, accepted), then its points and
  // material coordinates.
  std::vector<CellId> ids;
  for (int c = 0; c < sys.num_cells(); ++c) ids.push_back(sys.cell_id(c));
  const auto results = compute_each(*cells.work, ids, [&](CellId id) {
    const int c = sys.index_of(id);
    const CellModel& m = sys.cell(c);
    Eigen::Map<const Eigen::Matrix3Xd> X(cells.y.data() + sys.first_dof(c), 3, m.num_vertices());
    Eigen::Matrix3Xd moved = X, material = cells.material.at(id);
    const auto before = measure_surface(*m.table, moved);
    const ReparametrisationReport r = reparametrise(*m.mesh, *m.table, moved, options_, &material);
    const auto after = measure_surface(*m.table, moved);
    const double dV = after.volume / before.volume - 1, dA = after.area / before.area - 1;
    // A reparametrisation must not change the shape: refuse one that visibly does.
    const bool accepted = std::abs(dV) <= 1e-3 && std::abs(dA) <= 1e-3 && r.energy_after < r.energy_before;
    std::vector<double> out = {r.max_I_before, r.max_I_after, double(r.iterations), dV, dA, accepted ? 1.0 : 0.0};
    out.insert(out.end(), moved.data(), moved.data() + moved.size());
    out.insert(out.end(), material.data(), material.data() + material.size());
    return out;
  });
  ReparametrisationRecord record{t, {}};
  for (int c = 0; c < sys.num_cells(); ++c) {
    const CellModel& m = sys.cell(c);
    const CellId id = sys.cell_id(c);
    const std::vector<double>& r = results.at(id);
    const bool accepted = r[5] != 0;
    record.cells.push_back({id, r[0], r[1], static_cast<int>(r[2]), r[3], r[4], accepted});
    if (!accepted) continue;
    const long n = 3L * m.num_vertices();
    std::copy(r.begin() + 6, r.begin() + 6 + n, cells.y.begin() + sys.first_dof(c));
    cells.material[id] = Eigen::Map<const Eigen::Matrix3Xd>(r.data() + 6 + n, 3, m.num_vertices());
    sys.set_tension(c, pattern_tension_at_points(cells.specs.at(id), *m.table, cells.material.at(id)));
  }
  last_ = t;
  records_.push_back(record);
  return EventOutcome{record.describe(), ""};
}

}  // namespace activesurf
