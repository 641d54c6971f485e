#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "assembly/cell_factory.hpp"
#include "integrators/ida_integrator.hpp"
#include "events/reparametrisation.hpp"
#include "integrators/semi_implicit_euler.hpp"
#include "io/config_reader.hpp"

namespace activesurf {

// One cell of a scenario: a fitted sphere or ellipsoid with its own parameters.
struct CellSpec {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Ones();  // a sphere of radius r has (r, r, r)
  int level = 2;
  CellParameters parameters;
};

// Cell growth (paper Sec. 3.4): every volume-constrained cell's target volume grows linearly,
// V0_I(t) = V0_I(birth) (1 + (t - t_birth) / t_D,I), doubling over its cycle time t_D,I =
// cycle_time (1 + spread u_I), u_I uniform in [-1, 1) drawn per cell from `seed`
// (counter_random.hpp). cycle_time 0: no growth.
// With `divide`, a cell divides at the end of its cycle (CellCycles): the plane through its
// volume centroid has the normal `plane` when given (every division), or, with
// `longest_axis`, Hertwig's rule (hertwig_normal: across the long axis), else one drawn
// uniformly on the sphere per mother from `seed`; the daughters start `separation` apart
// (default: the potential's optimal separation d* = r_min - l ln 2). A run that would hold
// more than `max_cells` cells at t_end is refused before it starts.
struct GrowthSpec {
  double cycle_time = 0, spread = 0;
  std::uint64_t seed = 1;
  bool divide = true;
  std::optional<Eigen::Vector3d> plane;
  bool longest_axis = false;
  double separation = 0;
  long max_cells = 1024;
  double cycle_time_of(std::uint64_t cell) const;
  bool divides() const { return cycle_time > 0 && divide; }
};

// The growth law (paper Sec. 3.4), the one place it is written: a cell born at t_b with volume
// V_b has the target volume V0(t) = V_b (1 + (t - t_b) / t_D) while it grows (its cycle time
// t_D > 0), and V_b without growth (t_D = 0).
void set_target_volume(PressureControl& p, double birth_volume, double birth_time, double cycle_time);

// A validated run description (docs/yaml-reference.md lists every key, unit and default).
struct Scenario {
  std::vector<CellSpec> cells;
  double t_end = 0, output_interval = 0, equilibrium_speed = 0;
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

// Tension at every quadrature point of cell c from its pattern and material coordinates.
std::vector<double> pattern_tension_at_points(const CellSpec& spec, const BasisTable& table,
                                              const Eigen::Matrix3Xd& material);
BuiltSystem build_system(const Scenario& s);
// The scenario's cell-cell adhesion, or none.
std::optional<AdhesionModel> adhesion_model(const Scenario& s);

// Unknowns of the DAE (3 per control vertex, one pressure per volume-constrained cell) and
// a peak-memory estimate from the measured ~45 kB per unknown of a single-cell IDA run with
// UMFPACK (levels 4 and 5: 0.39 GB, 1.3 GB; the sparse LU factors dominate).
long scenario_unknowns(const Scenario& s);
double estimated_memory_gb(const Scenario& s);

}  // namespace activesurf
