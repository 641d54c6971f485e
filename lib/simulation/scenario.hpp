#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "assembly/cell_factory.hpp"
#include "integrators/ida_integrator.hpp"
#include "events/cell_spec.hpp"
#include "events/reparametrisation.hpp"
#include "integrators/semi_implicit_euler.hpp"
#include "io/config_reader.hpp"
#include "simulation/initial_perturbation.hpp"

namespace activesurf {

// A validated run description (docs/yaml-reference.md lists every key, unit and default).
struct Scenario {
  std::vector<CellSpec> cells;
  double t_end = 0, output_interval = 0;
  // At rest (the run stops at an output time) when the shape speed falls below
  // equilibrium_speed, or when every reported observable changed by less than
  // equilibrium_rate per tau since the last frame (rest_criterion.hpp); 0 disables either.
  double equilibrium_speed = 0, equilibrium_rate = 0;
  std::string method = "ida";
  IdaOptions ida;
  EulerOptions euler;
  // Reparametrisation events: when the worst control triangle's I_e exceeds the threshold
  // (checked at output times) and/or every `period`; both 0 disables them.
  double reparametrisation_threshold = 0, reparametrisation_period = 0;
  ReparametrisationOptions reparametrisation;
  // Remeshing (a new control mesh of the cell's own limit surface): a
  // cell whose worst control triangle's aspect ratio exceeds remesh_aspect_ratio after
  // reparametrisation (an event function, and checked at every output and event stop; 0:
  // never). Daughters are born on the founder's icosphere and remeshed like any cell.
  double remesh_aspect_ratio = 0;
  // How: a refit of the cell's own icosphere (refit_star_shaped; CGAL where the cell is not
  // star-shaped from its centroid), or always CGAL's remeshing (remesh_limit_surface).
  bool remesh_on_icosphere = true;
  // Cell-cell adhesion (paper Eqs. 16, 25-27); depth 0 disables it.
  double adhesion_depth = 0, adhesion_width = 0.02, adhesion_r_min = 0.06, adhesion_skin = 0.02;
  int adhesion_quadrature_points = 12;
  int adhesion_quadrature_subdivisions = 0;
  // A cell's surface repels itself where it folds (not in the paper; AdhesionModel).
  bool adhesion_self_repulsion = false;
  GrowthSpec growth;
  InitialPerturbation perturbation;  // of the initial cells only (not of daughters or restarts)
  std::string output = "run.h5";
  std::string resolved;  // the configuration after overrides, as YAML text
};

// Reads and validates a scenario; throws ConfigError with a one-line message naming the key.
Scenario read_scenario(const std::string& file, const std::vector<std::string>& overrides = {});

// The cells of a scenario as a mechanics system and its initial state (pressures 0). Per-cell
// data is keyed by the cell's id in the system (the scenario's cells get ids 0, 1, ... in order).
struct BuiltSystem {
  std::unique_ptr<MechanicsSystem> system;
  std::vector<double> y0;
  // What each cell was made from, and the material coordinates carried by its control points
  // (the points of the initial unit sphere), to re-sample a tension pattern after reparametrisation.
  std::map<CellId, CellSpec> specs;
  std::map<CellId, Eigen::Matrix3Xd> material;
};

BuiltSystem build_system(const Scenario& s);
// The scenario's cell-cell adhesion, or none.
std::optional<AdhesionModel> adhesion_model(const Scenario& s);

// Unknowns of the DAE (3 per control vertex, one pressure per volume-constrained cell) and
// a peak-memory estimate from the measured ~45 kB per unknown of a single-cell IDA run with
// UMFPACK (levels 4 and 5: 0.39 GB, 1.3 GB; the sparse LU factors dominate).
long scenario_unknowns(const Scenario& s);
double estimated_memory_gb(const Scenario& s);

}  // namespace activesurf
