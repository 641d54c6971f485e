#pragma once
#include <memory>
#include <vector>

#include "model/bending_term.hpp"
#include "model/dissipation_terms.hpp"
#include "model/tension_term.hpp"

namespace activesurf {

// How a cell's pressure is set: imposed, or the Lagrange multiplier of V = V0(t).
struct PressureControl {
  bool constrained = true;
  double imposed = 0;        // used when !constrained
  double target_volume = 0;  // V0(0)
  double volume_rate = 0;    // dV0/dt (growth)
  // Baumgarte-type relaxation time of the velocity-level constraint (docs/design.md §2):
  // dV/dt = dV0/dt - (V - V0) / tau_V, so a volume error decays like exp(-t / tau_V).
  double tau_volume = 1;

  double V0(double t) const { return target_volume + volume_rate * t; }
};

// Everything that defines one cell's mechanics except its state.
struct CellModel {
  std::shared_ptr<const TriangleMesh> mesh;
  std::shared_ptr<const BasisTable> table;
  TensionTerm tension;
  BendingTerm bending;
  DissipationTerm dissipation;
  PressureControl pressure;
  // Energy terms beyond tension and bending (a program's own, docs/extending.md), evaluated
  // with them in every integrator; built for this cell's table by make_cell_on_mesh.
  std::vector<std::shared_ptr<const PointTerm>> extra_terms = {};

  int num_vertices() const { return mesh->num_vertices(); }
  bool has_pressure_dof() const { return pressure.constrained; }
  int num_dofs() const { return 3 * num_vertices() + (has_pressure_dof() ? 1 : 0); }
};

}  // namespace activesurf
