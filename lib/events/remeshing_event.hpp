#pragma once

#include "events/event.hpp"

namespace activesurf {

// What a remeshing did: when, and per cell its mesh before and after.
struct RemeshRecord {
  double time = 0;
  struct Cell {
    CellId id;
    int vertices_before, vertices_after;
    double aspect_before, aspect_after;  // worst control-triangle aspect ratio (1 = equilateral)
    double volume_change;                // relative, of the limit surface
    std::string method;                  // how (RemeshingEvent::remeshed_cell)
  };
  std::vector<Cell> cells;
  std::string describe() const;  // one line
};

// Remeshing: a cell whose worst control triangle's aspect ratio exceeds `threshold` (a root
// function; also checked at every stop) gets a new control net of its own limit surface,
// the volume kept. When `on_icosphere`: her founder's icosphere refitted (refit_star_shaped:
// the points placed along rays from her centroid) where she is star-shaped from it, that net
// relaxed along the surface (relax_control_net) where it is worse than the threshold or 2.5,
// which evens out the triangles the rays stretch at grazing angles; where she is not
// star-shaped, her own net relaxed so, or CGAL's mesh (remesh_limit_surface) where that finds
// no better net. Otherwise CGAL's mesh. CGAL's mesh is taken even where its worst ratio is
// above the old net's: with ~4x the vertices it resolves a thin wedge's sharp edge, which is
// what the old net, however even, cannot (docs/performance.md, Remeshing).
// The pressure is carried over as the consistent start's first guess; a patterned cell's
// material coordinates come from the nearest old limit point.
class RemeshingEvent : public Event {
 public:
  RemeshingEvent(double threshold, bool on_icosphere) : threshold_(threshold), on_icosphere_(on_icosphere) {}
  std::vector<RootFunction> root_functions(const CellPopulation& cells) override;
  std::optional<EventOutcome> apply(double t, CellPopulation& cells) override;
  const std::vector<RemeshRecord>& records() const { return records_; }

 private:
  // Cell c on a fresh control mesh of its limit surface at X (whose net's worst aspect ratio is
  // `aspect`): its model (pressure control kept), control points, material coordinates and
  // worst aspect ratio.
  struct CellOnMesh {
    CellModel model;
    Eigen::Matrix3Xd positions, material;
    double aspect_ratio = 0;
    std::string method;  // as in the record
  };
  // The net, computed by the process that computes cell c's work (CellWork), as the numbers
  // the others receive; on_new_net builds the cell on it, on every process.
  std::vector<double> remeshed_net(CellPopulation& cells, int c, const Eigen::Matrix3Xd& X, double aspect) const;
  CellOnMesh on_new_net(CellPopulation& cells, int c, const std::vector<double>& net) const;

  double threshold_;
  bool on_icosphere_;
  std::vector<RemeshRecord> records_;
};

}  // namespace activesurf
