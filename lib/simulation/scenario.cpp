#include "simulation/scenario.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "geometry/surface_integrals.hpp"
#include "io/text_parse.hpp"
#include "events/cell_cycles.hpp"
#include "parallel/petsc_preconditioner.hpp"  // petsc_built
#include "simulation/term_registry.hpp"

namespace activesurf {
namespace {

Eigen::Vector3d vec3(ConfigSection& c, const std::string& key, const Eigen::Vector3d& fallback) {
  if (!c.has(key)) return fallback;
  const auto v = c.require<std::vector<double>>(key);
  if (v.size() != 3) c.fail(key, "expected three numbers [x, y, z]");
  return {v[0], v[1], v[2]};
}

double non_negative(ConfigSection& c, const std::string& key, double fallback) {
  const double v = c.get<double>(key, fallback);
  if (!(v >= 0)) c.fail(key, "must be >= 0, got " + std::to_string(v));
  return v;
}

// The documented range of a cell's physical values (docs/yaml-reference.md, Ranges), in the
// scenario's units (the paper's: cell radius, mean tension and viscosity ~1). Within them
// every combination integrates as tested; beyond, the time scales and forces differ by so
// many orders that IDA's steps stall on round-off (a tension of 1e12 with a viscosity of 1:
// steps of 1e-6 at t = 1e-3, for ever) or overflow. A value outside is refused with its key.
struct Range {
  double low, high;  // of |value|; 0 itself is allowed where the key allows it
};
constexpr Range kMaterialRange{1e-3, 1e3};  // tension, viscosity, friction (bending: up to)
constexpr Range kLengthRange{1e-2, 1e2};    // radius, semi-axes
constexpr double kAdhesionDepthHigh = 1e5;

double in_range(ConfigSection& c, const std::string& key, double v, Range r) {
  if (v != 0 && (std::abs(v) < r.low || std::abs(v) > r.high))
    c.fail(key, format_number(v) + " is outside the documented range [" + format_number(r.low) + ", " + format_number(r.high) +
                    "] in the scenario's units (docs/yaml-reference.md, Ranges)");
  return v;
}

CellSpec read_cell(ConfigSection& c, int default_points, const std::vector<ExtraTerm>& common_terms) {
  CellSpec s;
  s.center = vec3(c, "center", Eigen::Vector3d::Zero());
  if (c.has("radius") && c.has("semi_axes")) c.fail("semi_axes", "give either radius or semi_axes, not both");
  if (c.has("semi_axes")) {
    s.semi_axes = vec3(c, "semi_axes", Eigen::Vector3d::Ones());
    for (int k = 0; k < 3; ++k) {
      if (!(s.semi_axes[k] > 0)) c.fail("semi_axes", "must be positive");
      in_range(c, "semi_axes", s.semi_axes[k], kLengthRange);
    }
  } else {
    s.semi_axes = Eigen::Vector3d::Constant(in_range(c, "radius", c.require_positive("radius"), kLengthRange));
  }
  // Control points carry ~16 significant digits: a cell a million radii from the origin keeps
  // only ~10 for its shape, and round-off then competes with the mesh.
  constexpr double kMaxOffsetInRadii = 1e6;
  if (s.center.cwiseAbs().maxCoeff() > kMaxOffsetInRadii * s.semi_axes.minCoeff())
    c.fail("center", "more than 1e6 cell radii from the origin: round-off in the control points would "
                     "compete with the shape (move the origin into the aggregate)");
  s.level = c.get<int>("level", 2);
  if (s.level < 1 || s.level > 6) c.fail("level", "must be in [1, 6], got " + std::to_string(s.level));
  auto& p = s.parameters;
  p.tension = in_range(c, "tension", c.require_positive("tension"), kMaterialRange);
  // Bending adds to the tension's stiffness: small moduli (the cap theory's limit) are harmless.
  p.kappa = in_range(c, "bending_modulus", non_negative(c, "bending_modulus", 0.0), {0, kMaterialRange.high});
  // Curvatures are inverse lengths: up to the inverse of the smallest radius.
  p.spontaneous_curvature = in_range(c, "spontaneous_curvature", c.get<double>("spontaneous_curvature", 0.0),
                                     {0, 1 / kLengthRange.low});
  p.viscosity = in_range(c, "viscosity", c.require_positive("viscosity"), kMaterialRange);
  p.friction = in_range(c, "friction", non_negative(c, "friction", 0.0), kMaterialRange);
  p.quadrature_points = default_points;
  p.extra_terms = common_terms;
  for (ExtraTerm& term : read_terms(c, "terms")) p.extra_terms.push_back(std::move(term));
  if (c.has("tension_pattern")) {
    for (auto& term : c.list("tension_pattern")) {
      HarmonicCoefficient h{term.require<int>("A"), term.require<int>("a"),
                            in_range(term, "value", term.require<double>("value"), {0, kMaterialRange.high})};
      if (h.A < 0 || h.A > kMaxPatternDegree)
        term.fail("A", "must be in [0, " + std::to_string(kMaxPatternDegree) + "], got " + std::to_string(h.A));
      if (std::abs(h.a) > h.A) term.fail("a", "need 0 <= |a| <= A");
      term.finish();
      p.tension_pattern.push_back(h);
    }
  }
  const std::string pressure = c.get<std::string>("pressure", "constrained");
  if (pressure == "constrained") {
    p.pressure.constrained = true;
    p.pressure.tau_volume = c.get<double>("volume_relaxation_time", 0.05);
    if (!(p.pressure.tau_volume > 0)) c.fail("volume_relaxation_time", "must be positive");
  } else {
    try {
      p.pressure.imposed = parse_number(pressure, "pressure");
    } catch (const std::exception&) {
      c.fail("pressure", "expected 'constrained' or a finite number, got '" + pressure + "'");
    }
    in_range(c, "pressure", p.pressure.imposed, {0, kMaterialRange.high});
    p.pressure.constrained = false;
    if (c.has("volume_relaxation_time"))
      c.fail("volume_relaxation_time", "applies only to pressure: constrained");
  }
  try {
    p.sphere_fit = sphere_fit_named(c.get<std::string>("sphere_fit", "limit_points"));
  } catch (const std::invalid_argument& e) {
    c.fail("sphere_fit", e.what());
  }
  if (p.sphere_fit != SphereFit::limit_points) {
    if (s.semi_axes.maxCoeff() != s.semi_axes.minCoeff())
      c.fail("sphere_fit", "fits a sphere: give radius (or equal semi_axes), not an ellipsoid");
    p.sphere_fit_scale = s.semi_axes[0];  // the cell is built on the unit sphere, then scaled
    const bool has_tension = p.tension_pattern.empty() || uniform_tension(p.tension_pattern, 1.0) != 0;
    if (p.sphere_fit == SphereFit::equilibrium && !has_tension && p.kappa == 0)
      c.fail("sphere_fit", "equilibrium needs a uniform tension (a tension_pattern term with A = 0) or bending");
  }
  c.finish();
  return s;
}

}  // namespace

namespace {

Scenario read_validated_scenario(const std::string& file, const std::vector<std::string>& overrides) {
  ConfigSection cfg = load_config(file, overrides);
  Scenario s;
  s.resolved = resolved_yaml(cfg);
  {
    auto t = cfg.section("time");
    s.t_end = t.require<double>("end");
    if (!(s.t_end >= 0)) t.fail("end", "must be >= 0, got " + std::to_string(s.t_end));
    s.output_interval = t.require_positive("output_interval");
    s.equilibrium_speed = non_negative(t, "equilibrium_speed", 0.0);
    s.equilibrium_rate = non_negative(t, "equilibrium_rate", 0.0);
    // Each frame holds every control point and limit point of every cell; beyond this many
    // the output interval is surely a slip (and the file would be huge).
    constexpr double kMaxFrames = 1e5;
    if (s.t_end / s.output_interval > kMaxFrames)
      t.fail("output_interval", "time.end / output_interval = " + format_number(s.t_end / s.output_interval) +
                                    " frames, more than " + format_number(kMaxFrames) + ": raise output_interval");
    t.finish();
  }
  {
    auto in = cfg.section("integrator");
    s.method = in.get<std::string>("method", "ida");
    if (s.method != "ida" && s.method != "euler") in.fail("method", "must be 'ida' or 'euler', got '" + s.method + "'");
    s.ida.relative_tolerance = in.get<double>("relative_tolerance", 1e-6);
    s.ida.absolute_tolerance = in.get<double>("absolute_tolerance", 1e-8);
    if (!(s.ida.relative_tolerance > 0 && s.ida.relative_tolerance < 1))
      in.fail("relative_tolerance", "must be in (0, 1): a relative error of 100 % accepts any step");
    if (!(s.ida.absolute_tolerance > 0)) in.fail("absolute_tolerance", "must be positive");
    s.ida.max_order = in.get<int>("max_order", 5);
    if (s.ida.max_order < 1 || s.ida.max_order > 5) in.fail("max_order", "must be in [1, 5]");
    s.ida.max_step = non_negative(in, "max_step", 0.0);
    s.ida.min_step = non_negative(in, "min_step", 0.0);
    if (s.ida.max_step > 0 && s.ida.min_step > s.ida.max_step)
      in.fail("min_step", "min_step " + format_number(s.ida.min_step) + " is above max_step " + format_number(s.ida.max_step));
    s.ida.max_steps = in.get<int>("max_steps", 100000);
    if (s.ida.max_steps <= 0) in.fail("max_steps", "must be positive");
    s.euler.dt = in.get<double>("dt", 0.01);
    if (!(s.euler.dt > 0)) in.fail("dt", "must be positive");
    // A fixed step that the run cannot take once, or so small that it could never end.
    constexpr double kMaxEulerSteps = 1e8;
    if (s.method == "euler" && s.t_end > 0 && s.euler.dt > s.t_end)
      in.fail("dt", "the Euler step " + format_number(s.euler.dt) + " is longer than the whole run (time.end " +
                        format_number(s.t_end) + ")");
    if (s.method == "euler" && s.t_end / s.euler.dt > kMaxEulerSteps)
      in.fail("dt", "time.end / dt = " + format_number(s.t_end / s.euler.dt) + " Euler steps, more than " +
                        format_number(kMaxEulerSteps) + ": the run would never end");
    s.euler.newton_tolerance = in.get<double>("newton_tolerance", 1e-10);
    if (!(s.euler.newton_tolerance > 0)) in.fail("newton_tolerance", "must be positive");
    LinearSolverOptions& ls = s.ida.linear_solver;
    try {
      ls.kind = parse_linear_solver(in.get<std::string>("linear_solver", "auto"));
    } catch (const std::invalid_argument& e) {
      in.fail("linear_solver", e.what());
    }
    ls.krylov_dimension = in.get<int>("krylov_dimension", ls.krylov_dimension);
    try {
      ls.distributed_blocks = parse_owned_blocks(in.get<std::string>("distributed_preconditioner", "rank"));
    } catch (const std::invalid_argument& e) {
      in.fail("distributed_preconditioner", e.what());
    }
    if (ls.distributed_blocks == OwnedBlocks::petsc && !petsc_built())
      in.fail("distributed_preconditioner", "'petsc': this build has no PETSc (install libpetsc-real-dev, configure again)");
    if (in.has("petsc_options") && ls.distributed_blocks != OwnedBlocks::petsc)
      in.fail("petsc_options", "applies to distributed_preconditioner: petsc only");
    ls.petsc_options = in.get<std::string>("petsc_options", ls.petsc_options);
    if (ls.krylov_dimension < 1 || ls.krylov_dimension > 500) in.fail("krylov_dimension", "must be in [1, 500]");
    ls.krylov_overlap = in.get<int>("krylov_overlap", 0);
    if (ls.krylov_overlap < 0 || ls.krylov_overlap > 3) in.fail("krylov_overlap", "must be in [0, 3]");
    if (ls.krylov_overlap > 0 && ls.kind != LinearSolverKind::krylov)
      in.fail("krylov_overlap", "applies to linear_solver: krylov only");
    s.ida.delta_cj_lsetup = in.get<double>("jacobian_cj_change", s.ida.delta_cj_lsetup);
    if (!(s.ida.delta_cj_lsetup > 0 && s.ida.delta_cj_lsetup < 1)) in.fail("jacobian_cj_change", "must be in (0, 1)");
    s.ida.suppress_algebraic = in.get<bool>("suppress_algebraic", s.ida.suppress_algebraic);
    s.ida.stop_at_outputs = in.get<bool>("stop_at_outputs", s.ida.stop_at_outputs);
    s.euler.linear_solver = ls;
    in.finish();
  }
  if (cfg.has("reparametrisation")) {
    auto r = cfg.section("reparametrisation");
    s.reparametrisation_threshold = non_negative(r, "quality_threshold", 0.0);
    if (s.reparametrisation_threshold > 0 && s.reparametrisation_threshold <= 6)
      r.fail("quality_threshold", "I_e is 6 for an equilateral triangle: the threshold must exceed 6");
    s.reparametrisation_period = non_negative(r, "period", 0.0);
    s.reparametrisation.mu = r.get<double>("mu", 1.0);
    s.reparametrisation.lambda = non_negative(r, "lambda", 1.0);
    if (!(s.reparametrisation.mu > 0)) r.fail("mu", "must be positive");
    s.reparametrisation.tolerance = r.get<double>("tolerance", 1e-2);
    if (!(s.reparametrisation.tolerance > 0 && s.reparametrisation.tolerance < 1)) r.fail("tolerance", "must be in (0, 1)");
    s.reparametrisation.max_iterations = r.get<int>("max_iterations", 100);
    if (s.reparametrisation.max_iterations <= 0) r.fail("max_iterations", "must be positive");
    s.reparametrisation.max_move = r.get<double>("max_move", 0.05);
    if (!(s.reparametrisation.max_move > 0 && s.reparametrisation.max_move <= 0.5)) r.fail("max_move", "must be in (0, 0.5]");
    r.finish();
  }
  if (cfg.has("remeshing")) {
    auto r = cfg.section("remeshing");
    s.remesh_aspect_ratio = non_negative(r, "aspect_ratio", 0.0);
    if (s.remesh_aspect_ratio > 0 && s.remesh_aspect_ratio < 2)
      r.fail("aspect_ratio", "a remeshed cell's worst triangle has an aspect ratio up to ~2.5 (1 = equilateral): "
                             "a threshold below 2 would remesh it again at once");
    const std::string method = r.get<std::string>("method", "icosphere");
    if (method != "icosphere" && method != "cgal") r.fail("method", "expected 'icosphere' or 'cgal', got '" + method + "'");
    s.remesh_on_icosphere = method == "icosphere";
    r.finish();
  }
  if (cfg.has("adhesion")) {
    auto a = cfg.section("adhesion");
    s.adhesion_depth = a.require<double>("depth");
    if (!(s.adhesion_depth >= 0)) a.fail("depth", "must be >= 0");
    // D in gamma_bar / l^2: the paper's strongest adhesion (D~ = D r_min l = 0.22 at
    // l = 0.02) is D ~ 200.
    in_range(a, "depth", s.adhesion_depth, {0, kAdhesionDepthHigh});
    s.adhesion_width = a.require_positive("width");
    s.adhesion_r_min = a.get<double>("r_min", 3 * s.adhesion_width);
    if (!(s.adhesion_r_min > 0)) a.fail("r_min", "must be positive");
    s.adhesion_skin = a.get<double>("skin", s.adhesion_width);
    if (!(s.adhesion_skin > 0)) a.fail("skin", "must be positive (the contact list is rebuilt after motions of skin / 2)");
    s.adhesion_quadrature_points = a.get<int>("quadrature_points", 12);
    try {
      triangle_rule(s.adhesion_quadrature_points);
    } catch (const std::invalid_argument& e) {
      a.fail("quadrature_points", e.what());
    }
    s.adhesion_quadrature_subdivisions = a.get<int>("quadrature_subdivisions", 0);
    if (s.adhesion_quadrature_subdivisions < 0 || s.adhesion_quadrature_subdivisions > 3)
      a.fail("quadrature_subdivisions", "must be 0, 1, 2 or 3 (4^k sub-triangles per element)");
    s.adhesion_self_repulsion = a.get<bool>("self_repulsion", false);
    if (s.adhesion_self_repulsion && s.adhesion_depth == 0)
      a.fail("self_repulsion", "needs depth > 0 (the repulsion is the potential's repulsive part, of depth D)");
    a.finish();
  }
  if (cfg.has("growth")) {
    auto g = cfg.section("growth");
    s.growth.cycle_time = g.require_positive("cycle_time");
    s.growth.spread = g.get<double>("cycle_time_spread", 0.0);
    if (!(s.growth.spread >= 0 && s.growth.spread < 1))
      g.fail("cycle_time_spread", "must be in [0, 1) (a fraction of cycle_time)");
    const int seed = g.get<int>("seed", 1);
    if (seed < 0) g.fail("seed", "must be >= 0");
    s.growth.seed = static_cast<std::uint64_t>(seed);
    s.growth.divide = g.get<bool>("divide", true);
    const YAML::Node plane = g.node()["division_plane"];
    if (plane && plane.IsScalar()) {
      const std::string rule = g.get<std::string>("division_plane", "random");
      if (rule != "random" && rule != "longest_axis")
        g.fail("division_plane", "expected random, longest_axis or a normal [x, y, z], got '" + rule + "'");
      s.growth.longest_axis = rule == "longest_axis";
    } else if (plane) {
      const Eigen::Vector3d n = vec3(g, "division_plane", Eigen::Vector3d::UnitZ());
      if (!(n.norm() > 0)) g.fail("division_plane", "the normal of the division plane must not be zero");
      s.growth.plane = n.normalized();
    }
    // d* = r_min - l ln 2: where the Morse potential's force is strongest (paper Sec. 3.4).
    const double optimal = s.adhesion_depth > 0 ? s.adhesion_r_min - s.adhesion_width * std::log(2.0) : 0.0;
    s.growth.separation = g.get<double>("separation", optimal);
    if (g.has("separation") && !(s.growth.separation > 0)) g.fail("separation", "must be positive");
    const int max_cells = g.get<int>("max_cells", 1024);
    if (max_cells < 1) g.fail("max_cells", "must be at least 1");
    s.growth.max_cells = max_cells;
    g.finish();
    // The seed decides the run: keep it, defaulted or not, in the configuration the output stores.
    if (!cfg.node()["growth"]["seed"]) {
      YAML::Node root = cfg.node();
      root["growth"]["seed"] = seed;
      s.resolved = resolved_yaml(cfg);
    }
  }
  if (cfg.has("perturbation")) {
    auto q = cfg.section("perturbation");
    s.perturbation.amplitude = q.get<double>("amplitude", 0.0);
    // Beyond a tenth of the radius the noise is no longer a perturbation: it folds the net.
    if (!(s.perturbation.amplitude >= 0 && s.perturbation.amplitude <= 0.1))
      q.fail("amplitude", "must be in [0, 0.1] (relative radial noise), got " + format_number(s.perturbation.amplitude));
    s.perturbation.rotate = q.get<bool>("rotate", false);
    const int seed = q.get<int>("seed", 1);
    if (seed < 0) q.fail("seed", "must be >= 0");
    s.perturbation.seed = static_cast<std::uint64_t>(seed);
    q.finish();
    if (!cfg.node()["perturbation"]["seed"]) {  // stored, like the growth seed
      YAML::Node root = cfg.node();
      root["perturbation"]["seed"] = seed;
      s.resolved = resolved_yaml(cfg);
    }
  }
  const int points = cfg.get<int>("quadrature_points", 6);
  try {
    triangle_rule(points);
  } catch (const std::invalid_argument& e) {
    cfg.fail("quadrature_points", e.what());
  }
  const std::vector<ExtraTerm> common_terms = read_terms(cfg, "terms");
  for (auto& cell : cfg.list("cells")) s.cells.push_back(read_cell(cell, points, common_terms));
  if (s.cells.empty()) cfg.fail("cells", "at least one cell is required");
  // The potential is short-ranged (paper Eq. 16): a cut-off r_min + 3 l (or a contact skin)
  // beyond a cell's diameter pairs every element of two cells with every other, and the
  // contact search and the coupled blocks then grow without bound.
  if (s.adhesion_depth > 0) {
    double smallest = std::numeric_limits<double>::infinity();
    for (const CellSpec& c : s.cells) smallest = std::min(smallest, 2 * c.semi_axes.minCoeff());
    const double reach = s.adhesion_r_min + 3 * s.adhesion_width;
    if (reach > smallest)
      cfg.fail("adhesion.width", "the potential reaches r_min + 3 width = " + format_number(reach) +
                                     ", more than the smallest cell's diameter " + format_number(smallest) +
                                     ": adhesion is short-ranged (lower width or r_min)");
    if (s.adhesion_skin > smallest)
      cfg.fail("adhesion.skin", "the contact skin " + format_number(s.adhesion_skin) + " exceeds the smallest cell's diameter " +
                                    format_number(smallest));
  }
  // Friction with the medium is what fixes a cell's rigid motion; without it (and without an
  // adhering neighbour) the DAE is singular and IDA only shrinks its step.
  const bool any_friction = std::any_of(s.cells.begin(), s.cells.end(), [](const CellSpec& c) {
    return c.parameters.friction > 0;
  });
  if (s.growth.cycle_time > 0)
    for (std::size_t k = 0; k < s.cells.size(); ++k)
      if (!s.cells[k].parameters.pressure.constrained)
        cfg.fail("cells[" + std::to_string(k) + "].pressure",
                 "growth needs a volume-constrained cell (pressure: constrained), not an imposed pressure");
  if (s.growth.divides()) {
    const long cells = cells_at(s.growth, static_cast<int>(s.cells.size()), s.t_end, s.growth.max_cells);
    if (cells > s.growth.max_cells)
      cfg.fail("growth.max_cells", "the divisions up to time.end would make more than " +
                                       std::to_string(s.growth.max_cells) + " cells: raise it or end earlier");
    // Only the potential's repulsion keeps two daughters, rounding up from their halves, apart.
    if (cells > static_cast<long>(s.cells.size()) && s.adhesion_depth <= 0)
      cfg.fail("growth.divide", "cells divide before time.end, which needs adhesion: nothing else keeps the "
                                "daughters from overlapping (or set growth.divide: false)");
    if (cells > static_cast<long>(s.cells.size()) && !(s.growth.separation > 0))
      cfg.fail("growth.separation", "adhesion r_min - width ln 2 is not positive: give the daughters' separation");
  }
  for (std::size_t k = 0; k < s.cells.size(); ++k)
    if (s.cells[k].parameters.friction == 0 && (s.adhesion_depth == 0 || !any_friction))
      cfg.fail("cells[" + std::to_string(k) + "].friction",
               s.adhesion_depth == 0 ? "must be positive: without adhesion nothing else fixes the cell's rigid motion"
                                     : "must be positive for at least one cell: nothing else fixes the aggregate's "
                                       "rigid motion");
  s.output = cfg.get<std::string>("output", "run.h5");
  if (s.output.empty()) cfg.fail("output", "a file name must not be empty");
  cfg.finish();
  return s;
}

}  // namespace

Scenario read_scenario(const std::string& file, const std::vector<std::string>& overrides) {
  // Our checks name the key; anything yaml-cpp itself still objects to is named by the file.
  try {
    return read_validated_scenario(file, overrides);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + ": " + e.msg);
  }
}

long scenario_unknowns(const Scenario& s) {
  long n = 0;
  for (const CellSpec& c : s.cells) {
    const long vertices = 10L * (1L << (2 * c.level)) + 2;  // icosphere refined `level` times
    n += 3 * vertices + (c.parameters.pressure.constrained ? 1 : 0);
  }
  return n;
}

double estimated_memory_gb(const Scenario& s) { return 45e3 * double(scenario_unknowns(s)) / 1e9; }

std::optional<AdhesionModel> adhesion_model(const Scenario& s) {
  if (s.adhesion_depth <= 0) return std::nullopt;
  AdhesionModel m{AdhesionTerm(AdhesionPotential(s.adhesion_depth, s.adhesion_width, s.adhesion_r_min)),
                  subdivided_rule(triangle_rule(s.adhesion_quadrature_points), s.adhesion_quadrature_subdivisions),
                  s.adhesion_skin};
  if (s.adhesion_self_repulsion) m.self_repulsion = AdhesionTerm(m.term.potential().repulsive_part());
  return m;
}

BuiltSystem build_system(const Scenario& s) {
  BuiltSystem out;
  out.system = std::make_unique<MechanicsSystem>(adhesion_model(s));
  for (std::size_t k = 0; k < s.cells.size(); ++k) {
    const CellSpec& spec = s.cells[k];
    // An ellipsoid is the affine image of the unit sphere; the limit surface follows the
    // control points exactly under affine maps.
    SphereCell cell = make_sphere_cell(spec.level, 1.0, Eigen::Vector3d::Zero(), spec.parameters);
    Eigen::Matrix3Xd material = cell.positions;
    if (s.perturbation.active()) {
      perturb_initial_cell(cell.positions, material, *cell.model.table, s.perturbation, k);
      // The pattern stays where the scenario put it, on the turned mesh's material points.
      if (!spec.parameters.tension_pattern.empty())
        cell.model.tension =
            TensionTerm(*cell.model.table, pattern_tension_at_points(spec, *cell.model.table, material));
    }
    cell.positions = (spec.semi_axes.asDiagonal() * cell.positions).colwise() + spec.center;
    // Born at t = 0 with its initial volume. The scenario's cells get ids 0, 1, ... in order
    // (add_cell below), the counter of their draws.
    if (cell.model.pressure.constrained)
      set_target_volume(cell.model.pressure, measure_surface(*cell.model.table, cell.positions).volume, 0.0,
                        s.growth.cycle_time_of(k));
    out.y0.insert(out.y0.end(), cell.positions.data(), cell.positions.data() + cell.positions.size());
    if (cell.model.pressure.constrained) out.y0.push_back(0.0);
    const CellId id = out.system->add_cell(std::move(cell.model));
    out.specs[id] = spec;
    out.material[id] = material;
  }
  out.system->update_contacts(out.y0.data(), true);
  return out;
}

}  // namespace activesurf
