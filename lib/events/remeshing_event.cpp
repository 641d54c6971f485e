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

namespace {

// Which mesh a new net is on, and how it was made (the record's words): what travels from the
// process that computes a remesh to the others (RemeshingEvent::remeshed_net's numbers).
enum class NetMesh { founders_icosphere = 0, own = 1, new_mesh = 2 };
enum Method { by_refit, by_refit_relaxed, by_own_relaxed, by_cgal, by_cgal_after_relaxation };  // kMethods' order
const char* const kMethods[] = {"icosphere refit", "icosphere refit, relaxed", "relaxed", "CGAL",
                                "CGAL, as relaxation found no better net"};

}  // namespace

std::vector<double> RemeshingEvent::remeshed_net(CellPopulation& cells, int c, const Eigen::Matrix3Xd& X,
                                                 double aspect) const {
  const CellModel& old = cells.system->cell(c);
  const CellId id = cells.system->cell_id(c);
  const CellSpec& spec = cells.specs.at(id);
  NetMesh on = NetMesh::new_mesh;
  Method method = by_cgal;
  std::shared_ptr<const TriangleMesh> mesh;
  Eigen::Matrix3Xd positions;
  if (on_icosphere_) {
    // Below the net's own ratio too: at a located root that ratio is the threshold only to
    // IDA's root tolerance, maybe just under it, and a net already as good as asked for is
    // returned unrelaxed (relax_control_net) — which would send the cell needlessly to CGAL's
    // 4x dearer mesh.
    const double well_shaped = std::min({threshold_, kWellShapedAspectRatio, (1 - 1e-3) * aspect});
    if (std::optional<Remeshed> refit = refit_star_shaped(*old.mesh, X, make_icosphere(spec.level))) {
      // The founder's own mesh (so the cell shares patterns and tables again), on the refitted
      // points.
      on = NetMesh::founders_icosphere;
      mesh = cells.founder_template(cells.lineage.at(id).founder).model.mesh;
      Remeshed relaxed = relax_control_net(*mesh, refit->control.positions, well_shaped);
      positions = std::move(relaxed.control.positions);
      method = relaxed.sweeps > 0 ? by_refit_relaxed : by_refit;
    } else if (Remeshed relaxed = relax_control_net(*old.mesh, X, well_shaped); relaxed.sweeps > 0) {  // a better net
      on = NetMesh::own;
      mesh = old.mesh;
      positions = std::move(relaxed.control.positions);
      method = by_own_relaxed;
    } else {
      // On a thin wedge's sharp edge the relaxation can find no better net; CGAL's mesh (with
      // ~4x the vertices) is the way out there (growth seed 2 at l~ = 0.1 kept her net at 2.60
      // and folded at t = 5).
      method = by_cgal_after_relaxation;
    }
  }
  if (on == NetMesh::new_mesh) {
    const double area = measure_surface(*old.table, X).area;
    Remeshed r = remesh_limit_surface(*old.mesh, X, target_edge(area, spec.level));
    mesh = std::make_shared<const TriangleMesh>(std::move(r.control.mesh));
    positions = std::move(r.control.positions);
  }
  Eigen::Matrix3Xd material = positions;  // unused without a pattern; kept the size of the positions
  if (!spec.parameters.tension_pattern.empty()) {
    const Tessellation surface = cells.tessellator(c).tessellate(X);
    const Tessellation old_material = cells.tessellator(c).tessellate(cells.material.at(id));
    material = nearest_material(surface, old_material, positions);
  }
  // kind, method, worst aspect ratio, vertices, triangles (their corners if a new mesh),
  // control points, material coordinates.
  std::vector<double> net = {double(on), double(method), worst_aspect_ratio(*mesh, positions),
                             double(positions.cols()), double(mesh->num_triangles())};
  if (on == NetMesh::new_mesh)
    for (const Triangle& t : mesh->triangles()) net.insert(net.end(), t.begin(), t.end());
  net.insert(net.end(), positions.data(), positions.data() + positions.size());
  net.insert(net.end(), material.data(), material.data() + material.size());
  return net;
}

RemeshingEvent::CellOnMesh RemeshingEvent::on_new_net(CellPopulation& cells, int c, const std::vector<double>& net) const {
  const CellModel& old = cells.system->cell(c);
  const CellId id = cells.system->cell_id(c);
  const CellSpec& spec = cells.specs.at(id);
  const auto on = static_cast<NetMesh>(net[0]);
  const int vertices = static_cast<int>(net[3]), triangles = static_cast<int>(net[4]);
  std::size_t at = 5;
  CellOnMesh out{old, {}, {}, net[2], kMethods[static_cast<int>(net[1])]};
  if (on == NetMesh::founders_icosphere) {
    out.model = cells.founder_template(cells.lineage.at(id).founder).model;
  } else if (on == NetMesh::new_mesh) {
    std::vector<Triangle> corners(triangles);
    for (Triangle& t : corners)
      for (int& v : t) v = static_cast<int>(net[at++]);
    out.model = make_cell_on_mesh(std::make_shared<const TriangleMesh>(vertices, std::move(corners)), spec.parameters);
  }
  out.positions = Eigen::Map<const Eigen::Matrix3Xd>(net.data() + at, 3, vertices);
  out.material = Eigen::Map<const Eigen::Matrix3Xd>(net.data() + at + 3 * vertices, 3, vertices);
  out.model.pressure = old.pressure;
  if (!spec.parameters.tension_pattern.empty())
    out.model.tension = TensionTerm(*out.model.table, pattern_tension_at_points(spec, *out.model.table, out.material));
  return out;
}

std::optional<EventOutcome> RemeshingEvent::apply(double t, CellPopulation& cells) {
  if (threshold_ <= 0) return std::nullopt;
  MechanicsSystem& sys = *cells.system;
  const std::vector<double>& y = cells.y;
  auto points_of = [&](int c) {
    return Eigen::Map<const Eigen::Matrix3Xd>(y.data() + sys.first_dof(c), 3, sys.cell(c).num_vertices());
  };
  std::vector<CellId> due_cells;
  std::map<CellId, double> aspect_of;
  for (int c = 0; c < sys.num_cells(); ++c) {
    const CellId id = sys.cell_id(c);
    const double aspect = worst_aspect_ratio(*sys.cell(c).mesh, points_of(c));
    // At a located root the worst ratio equals the threshold to IDA's root tolerance. A cell
    // whose remeshed net came out above the threshold (a sharp rim the target edge does not
    // resolve) is remeshed again only once its ratio has grown by a quarter since: remeshing it
    // at every stop would give the same net again and restart the integrator each time. One
    // whose net came out below the threshold is remeshed at the threshold again (a level-3
    // cell remeshed to 2.24 reached 2.73 before 1.25 x 2.24 when this applied to every cell).
    const auto last = cells.remeshed_aspect.find(id);
    const bool came_out_above = last != cells.remeshed_aspect.end() && last->second > threshold_;
    const double due = came_out_above ? 1.25 * last->second : threshold_ * (1 - 1e-6);
    if (aspect > due) due_cells.push_back(id), aspect_of[id] = aspect;
  }
  if (due_cells.empty()) return std::nullopt;
  const auto nets = compute_each(*cells.work, due_cells, [&](CellId id) {
    const int c = sys.index_of(id);
    return remeshed_net(cells, c, points_of(c), aspect_of.at(id));
  });
  RemeshRecord record{t, {}};
  std::vector<double> next;
  std::vector<std::pair<CellId, CellOnMesh>> replaced;
  for (int c = 0; c < sys.num_cells(); ++c) {
    const CellModel& m = sys.cell(c);
    const CellId id = sys.cell_id(c);
    const auto own = y.begin() + sys.first_dof(c);
    const auto net = nets.find(id);
    if (net == nets.end()) {
      next.insert(next.end(), own, own + m.num_dofs());
      continue;
    }
    CellOnMesh fresh = on_new_net(cells, c, net->second);
    const double before = measure_surface(*m.table, points_of(c)).volume;
    const double after = measure_surface(*fresh.model.table, fresh.positions).volume;
    record.cells.push_back({id, m.num_vertices(), fresh.model.num_vertices(), aspect_of.at(id), fresh.aspect_ratio,
                            after / before - 1, fresh.method});
    next.insert(next.end(), fresh.positions.data(), fresh.positions.data() + fresh.positions.size());
    // The pressure as it was: a first guess, which the consistent start re-solves.
    if (m.has_pressure_dof()) next.push_back(y[sys.pressure_dof(c)]);
    replaced.emplace_back(id, std::move(fresh));
  }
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
