#include "events/remeshing_event.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "events/material_points.hpp"
#include "geometry/net_relaxation.hpp"
#include "geometry/remesh.hpp"
#include "geometry/star_refit.hpp"
#include "geometry/surface_integrals.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/mesh_quality.hpp"

namespace activesurf {
namespace {

// The target edge of a remeshed cell of level L. The surface of a remeshed mesh is that of the
// coarse mesh CGAL makes at twice the target (remesh_limit_surface, step 4), so that coarse
// mesh gets the resolution of the cell's level: equilateral triangles as many as the level's
// icosphere has (20 * 4^L) covering the cell's area A. The control net is one subdivision
// finer: ~4x the level's vertices. Measured on a spheroid 2.6 x 0.62 x 0.62 at level 2 (tips of
// curvature radius 0.15): a coarse mesh at the level's own count (target = the level's edge)
// gives aspect ratios of 8-12 and a volume 13 % short before its rescaling; at this target
// 2.3 and 0.4 %.
double target_edge(double area, int level) {
  const double triangles = 20.0 * std::pow(4.0, level);
  return 0.5 * std::sqrt(4.0 * area / (std::sqrt(3.0) * triangles));
}

}  // namespace

std::string RemeshRecord::describe() const {
  std::string out = "remeshing at t = " + std::to_string(time) + ":";
  for (const Cell& c : cells) {
    char buf[200];
    std::snprintf(buf, sizeof buf, " cell %ld aspect ratio %.2f -> %.2f, %d -> %d vertices (%s, volume %+.1e)",
                  static_cast<long>(c.id), c.aspect_before, c.aspect_after, c.vertices_before, c.vertices_after,
                  c.method.c_str(), c.volume_change);
    out += buf;
  }
  return out;
}

std::vector<Event::RootFunction> RemeshingEvent::root_functions(const CellPopulation& cells) {
  if (threshold_ <= 0) return {};
  const MechanicsSystem* system = cells.system.get();
  return {{threshold_, cell_measure(system, [](const TriangleMesh& mesh, const auto& X) { return worst_aspect_ratio(mesh, X); })}};
}

RemeshingEvent::CellOnMesh RemeshingEvent::remeshed_cell(CellPopulation& cells, int c, const Eigen::Matrix3Xd& X,
                                                        double aspect) const {
  const CellModel& old = cells.system->cell(c);
  const CellId id = cells.system->cell_id(c);
  const CellSpec& spec = cells.specs.at(id);
  CellOnMesh out{old, {}, {}, 0, "CGAL"};
  bool done = false;
  if (on_icosphere_) {
    // Below the net's own ratio too: at a located root that ratio is the threshold only to
    // IDA's root tolerance, maybe just under it, and a net already as good as asked for is
    // returned unrelaxed (relax_control_net) — which would send the cell needlessly to CGAL's
    // 4x dearer mesh.
    const double well_shaped = std::min({threshold_, kWellShapedAspectRatio, (1 - 1e-3) * aspect});
    if (std::optional<Remeshed> refit = refit_star_shaped(*old.mesh, X, make_icosphere(spec.level))) {
      // The founder's own model: its mesh (so the cell shares patterns and tables again) and
      // parameters, on the refitted points.
      out.model = cells.founder_template(cells.lineage.at(id).founder).model;
      Remeshed relaxed = relax_control_net(*out.model.mesh, refit->control.positions, well_shaped);
      out.positions = std::move(relaxed.control.positions);
      out.method = relaxed.sweeps > 0 ? "icosphere refit, relaxed" : "icosphere refit";
      done = true;
    } else if (Remeshed relaxed = relax_control_net(*old.mesh, X, well_shaped); relaxed.sweeps > 0) {  // a better net
      out.positions = std::move(relaxed.control.positions);
      out.method = "relaxed";
      done = true;
    } else {
      // On a thin wedge's sharp edge the relaxation can find no better net; CGAL's mesh (with
      // ~4x the vertices) is the way out there (growth seed 2 at l~ = 0.1 kept her net at 2.60
      // and folded at t = 5).
      out.method = "CGAL, as relaxation found no better net";
    }
  }
  if (!done) {
    const double area = measure_surface(*old.table, X).area;
    Remeshed r = remesh_limit_surface(*old.mesh, X, target_edge(area, spec.level));
    out.model = make_cell_on_mesh(std::make_shared<const TriangleMesh>(r.control.mesh), spec.parameters);
    out.positions = std::move(r.control.positions);
  }
  out.model.pressure = old.pressure;
  out.aspect_ratio = worst_aspect_ratio(*out.model.mesh, out.positions);
  if (!spec.parameters.tension_pattern.empty()) {
    const Tessellation surface = cells.tessellator(c).tessellate(X);
    const Tessellation material = cells.tessellator(c).tessellate(cells.material.at(id));
    out.material = nearest_material(surface, material, out.positions);
    out.model.tension = TensionTerm(*out.model.table, pattern_tension_at_points(spec, *out.model.table, out.material));
  } else {
    out.material = out.positions;  // unused without a pattern; kept the size of the positions
  }
  return out;
}

std::optional<EventOutcome> RemeshingEvent::apply(double t, CellPopulation& cells) {
  if (threshold_ <= 0) return std::nullopt;
  MechanicsSystem& sys = *cells.system;
  const std::vector<double>& y = cells.y;
  RemeshRecord record{t, {}};
  std::vector<double> next;
  std::vector<std::pair<CellId, CellOnMesh>> replaced;
  for (int c = 0; c < sys.num_cells(); ++c) {
    const CellModel& m = sys.cell(c);
    const CellId id = sys.cell_id(c);
    const Eigen::Map<const Eigen::Matrix3Xd> X(y.data() + sys.first_dof(c), 3, m.num_vertices());
    const double aspect = worst_aspect_ratio(*m.mesh, X);
    const auto own = y.begin() + sys.first_dof(c);
    // At a located root the worst ratio equals the threshold to IDA's root tolerance. A cell
    // whose remeshed net came out above the threshold (a sharp rim the target edge does not
    // resolve) is remeshed again only once its ratio has grown by a quarter since: remeshing it
    // at every stop would give the same net again and restart the integrator each time. One
    // whose net came out below the threshold is remeshed at the threshold again (a level-3
    // cell remeshed to 2.24 reached 2.73 before 1.25 x 2.24 when this applied to every cell).
    const auto last = cells.remeshed_aspect.find(id);
    const bool came_out_above = last != cells.remeshed_aspect.end() && last->second > threshold_;
    const double due = came_out_above ? 1.25 * last->second : threshold_ * (1 - 1e-6);
    if (aspect <= due) {
      next.insert(next.end(), own, own + m.num_dofs());
      continue;
    }
    CellOnMesh fresh = remeshed_cell(cells, c, X, aspect);
    const double before = measure_surface(*m.table, X).volume;
    const double after = measure_surface(*fresh.model.table, fresh.positions).volume;
    record.cells.push_back({id, m.num_vertices(), fresh.model.num_vertices(), aspect, fresh.aspect_ratio,
                            after / before - 1, fresh.method});
    next.insert(next.end(), fresh.positions.data(), fresh.positions.data() + fresh.positions.size());
    // The pressure as it was: a first guess, which the consistent start re-solves.
    if (m.has_pressure_dof()) next.push_back(y[sys.pressure_dof(c)]);
    replaced.emplace_back(id, std::move(fresh));
  }
  if (replaced.empty()) return std::nullopt;
  for (auto& [id, fresh] : replaced) {
    cells.remeshed_aspect[id] = fresh.aspect_ratio;
    cells.material[id] = std::move(fresh.material);
    sys.replace_cell(id, std::move(fresh.model));
    cells.forget_mesh(id);
  }
  cells.y = std::move(next);
  records_.push_back(record);
  return EventOutcome{record.describe(), ""};
}

}  // namespace activesurf
