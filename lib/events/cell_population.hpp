#pragma once
#include <Eigen/SparseCore>

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "assembly/mechanics_system.hpp"
#include "events/cell_spec.hpp"
#include "events/cell_work.hpp"
#include "geometry/limit_tessellation.hpp"
#include "geometry/surface_intersections.hpp"
#include "io/trajectory_file.hpp"

namespace activesurf {

// The living cells of a run as the events read and change them: the mechanics system, the
// state y laid out as the system is, and per cell id what the cell was made from (its
// founder's spec), the material coordinates carried by its control points (to re-sample a
// tension pattern after its points moved) and its lineage (kept for every cell that ever
// lived), and the remeshing event's memory. Also what is derived from a cell's mesh and kept while the mesh lives (the limit
// tessellator, the limit-position matrix): an event that gives a cell a new mesh calls
// forget_mesh.
struct CellPopulation {
  CellPopulation(std::vector<CellSpec> founders, std::unique_ptr<MechanicsSystem> system, std::vector<double> y,
                 std::map<CellId, CellSpec> specs, std::map<CellId, Eigen::Matrix3Xd> material);

  std::vector<CellSpec> founders;  // the scenario's cells, in order
  std::unique_ptr<MechanicsSystem> system;
  std::vector<double> y;
  std::map<CellId, CellSpec> specs;
  std::map<CellId, Eigen::Matrix3Xd> material;
  std::map<CellId, CellLineage> lineage;
  // The worst aspect ratio of a cell's net right after its last remesh (cells never remeshed
  // are absent): what decides when the remeshing event remeshes it again. Part of the state
  // a frame stores, so a restart decides alike.
  std::map<CellId, double> remeshed_aspect;
  // Who computes the events' per-cell work (every cell here, unless a distributed run says
  // otherwise: Simulation sets each cell's owner at every stop).
  std::shared_ptr<const CellWork> work = std::make_shared<CellWork>();

  // A fresh id, never used in this run (ids grow: a daughter's is larger than every id before).
  CellId new_id() { return next_id_++; }
  void note_id(CellId id) { next_id_ = std::max(next_id_, id + 1); }
  // A fresh cell of founder `founder`'s parameters on its unit icosphere, and those points.
  const SphereCell& founder_template(int founder);
  // Cell c's limit-surface tessellator and control -> limit point matrix (for its current mesh).
  const LimitTessellator& tessellator(int c);
  const Eigen::SparseMatrix<double>& limit_matrix(int c);
  void forget_mesh(CellId id);
  // Cell c's limit surface at state `state` (laid out as the system).
  Tessellation limit_surface(int c, const std::vector<double>& state);
  // The crossing control elements of the cells' limit surfaces at `state` (crossing_elements,
  // up to max_reported per process), found by the processes that compute the cells' work
  // (`work`): each looks for the crossings her cells take part in, on the surfaces of her
  // cells and of those whose control-point boxes overlap theirs, and every process receives
  // the union. A Loop limit surface lies in the convex hull of its control points (its points
  // are convex combinations of them), so two surfaces that cross have overlapping boxes: the
  // union is empty exactly when a search over every cell finds nothing. `surfaces` (optional,
  // one per cell): tessellations already made are used, those made are stored. Collective
  // when `work` is.
  std::set<ElementCrossing> crossings(const std::vector<double>& state, std::vector<Tessellation>* surfaces = nullptr,
                                      std::size_t max_reported = 16);
  // Crossing control elements named: "" for none, else the first three,
  // "cell 3 element 12 with itself element 40, ...".
  std::string describe(const std::set<ElementCrossing>& crossings) const;
  // describe(crossings(state)).
  std::string intersections(const std::vector<double>& state) { return describe(crossings(state)); }

 private:
  CellId next_id_ = 0;
  std::map<int, SphereCell> templates_;  // per founder
  std::map<CellId, LimitTessellator> tessellators_;
  std::map<CellId, Eigen::SparseMatrix<double>> limit_matrices_;
};

// f(cell's mesh, its control points x) as the measure of a CellEventFunction (cell_event_function.hpp).
template <class PerCell>
std::function<double(int, const double*)> cell_measure(const MechanicsSystem* s, PerCell f) {
  return [s, f](int c, const double* x) {
    return f(*s->cell(c).mesh, Eigen::Map<const Eigen::Matrix3Xd>(x, 3, s->cell(c).num_vertices()));
  };
}

}  // namespace activesurf
