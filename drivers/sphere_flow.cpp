// Single-cell flow validation (paper Sec. 3.1): for each bending modulus and mesh level, the
// instantaneous flow of a sphere with a tension pattern against the analytic solution.
// Usage: activesurf-flow SCENARIO.yaml [--output FILE.h5] [--force] (--help for more)
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>

#include "studies/sphere_flow_study.hpp"
#include "app/blas_startup.hpp"
#include "app/command_line.hpp"
#include "studies/sphere_convergence.hpp"
#include "io/config_reader.hpp"
#include "io/hdf5_file.hpp"
#include "io/output_file.hpp"

using namespace activesurf;

namespace {

struct Scenario {
  SphereFlowSetup setup;
  std::vector<double> kappas;
  std::vector<int> levels;
  std::string output;
};

Scenario read_scenario(const std::string& file) {
  ConfigSection cfg = load_config(file);
  Scenario s;
  auto& ph = s.setup.physics;
  ph.radius = cfg.require_positive("radius");
  ph.eta = cfg.require_positive("viscosity");
  ph.xi = cfg.require<double>("friction");
  if (!(ph.xi >= 0)) cfg.fail("friction", "must be >= 0");
  ph.c0 = cfg.get<double>("spontaneous_curvature", 0.0);
  ph.pressure = cfg.require<double>("pressure");
  s.kappas = cfg.require<std::vector<double>>("bending_moduli");
  for (double k : s.kappas)
    if (!(k >= 0)) cfg.fail("bending_moduli", "each bending modulus must be >= 0");
  s.levels = cfg.require<std::vector<int>>("levels");
  for (int l : s.levels)
    if (l < 1 || l > 6) cfg.fail("levels", "each level must be in [1, 6], got " + std::to_string(l));
  s.setup.quadrature_points = cfg.get<int>("quadrature_points", 6);
  try {
    triangle_rule(s.setup.quadrature_points);
  } catch (const std::invalid_argument& e) {
    cfg.fail("quadrature_points", e.what());
  }
  try {
    s.setup.sphere_fit = sphere_fit_named(cfg.get<std::string>("sphere_fit", "limit_points"));
  } catch (const std::invalid_argument& e) {
    cfg.fail("sphere_fit", e.what());
  }
  s.output = cfg.get<std::string>("output", "sphere_flow.h5");
  if (s.output.empty()) cfg.fail("output", "a file name must not be empty");
  for (auto& term : cfg.list("tension_pattern")) {
    HarmonicCoefficient c{term.require<int>("A"), term.require<int>("a"), term.require<double>("value")};
    if (c.A < 0 || c.A > kMaxPatternDegree)
      term.fail("A", "must be in [0, " + std::to_string(kMaxPatternDegree) + "], got " + std::to_string(c.A));
    if (std::abs(c.a) > c.A) term.fail("a", "need 0 <= |a| <= A");
    term.finish();
    ph.tension.push_back(c);
  }
  if (s.setup.sphere_fit == SphereFit::equilibrium) {
    const double uniform = uniform_tension(ph.tension, 1.0);
    for (double k : s.kappas)
      if (uniform == 0 && k == 0)
        cfg.fail("sphere_fit", "equilibrium needs a uniform tension (A = 0) or bending: neither is given for bending modulus 0");
  }
  cfg.finish();
  return s;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

int main(int argc, char** argv) {
  configure_blas_or_exit("activesurf-flow", argv);
  CLI::App app("Instantaneous flow of a sphere with a tension pattern against the analytic solution "
               "(paper Sec. 3.1), for each bending modulus and mesh level.", "activesurf-flow");
  std::string file, output;
  bool force = false;
  app.add_option("scenario", file, "the study (YAML, docs/sphere-flow.md)")->required();
  app.add_option("--output", output, "HDF5 file, replacing the scenario's 'output'")->check(non_empty_path);
  app.add_flag("--force", force, "replace an existing output file (never the scenario)");
  app.footer("Exit codes: 0 done, 1 bad input, 2 bad command line.");
  add_version_flag(app);
  if (const auto code = parse_command_line(app, argc, argv)) return *code;
  try {
    Scenario s = read_scenario(file);
    if (!output.empty()) s.output = output;
    check_output_file(s.output, {file}, force);

    Hdf5File out = Hdf5File::create(s.output);
    out.attribute("/", "scenario", file_text(file));
    out.attribute("/", "code", std::string("activesurf-flow ") + version);
    out.attribute("/", "layout", "case_<k>/level_<L>/{positions,velocities} (N x 3), triangles (T x 3); "
                                 "case_<k>/convergence (levels x 4: level, h, error, gradient_error)");
    SundialsContext ctx;
    for (std::size_t k = 0; k < s.kappas.size(); ++k) {
      s.setup.physics.kappa = s.kappas[k];
      const std::string group = "/case_" + std::to_string(k);
      out.attribute(group, "kappa", s.kappas[k]);
      std::printf("kappa = %g\n%5s %8s %10s %12s %8s %15s %8s\n", s.kappas[k], "level", "N_v", "h/l", "L2 error",
                  "order", "gradient-driven", "order");
      std::vector<double> h, err, grad, table;
      for (int level : s.levels) {
        const SphereFlowLevel r = run_sphere_flow_level(level, s.setup, ctx);
        h.push_back(r.h), err.push_back(r.error), grad.push_back(r.gradient_error);
        const int n = static_cast<int>(r.positions.cols());
        std::printf("%5d %8d %10.4f %12.4e", level, n, r.h / s.setup.physics.radius, r.error);
        if (h.size() > 1) std::printf(" %8.2f %15.4e %8.2f\n", observed_orders(h, err).back(), r.gradient_error,
                                      observed_orders(h, grad).back());
        else std::printf(" %8s %15.4e %8s\n", "-", r.gradient_error, "-");
        const std::string lg = group + "/level_" + std::to_string(level);
        const auto N = static_cast<hsize_t>(n);
        out.write(lg + "/positions", std::vector<double>(r.positions.data(), r.positions.data() + 3 * n), {N, 3});
        out.write(lg + "/velocities", std::vector<double>(r.velocities.data(), r.velocities.data() + 3 * n), {N, 3});
        std::vector<int> tris;
        for (const auto& t : r.triangles) tris.insert(tris.end(), t.begin(), t.end());
        out.write(lg + "/triangles", tris, {static_cast<hsize_t>(r.triangles.size()), 3});
        out.attribute(lg, "h", r.h);
        out.attribute(lg, "error", r.error);
        out.attribute(lg, "gradient_error", r.gradient_error);
        table.insert(table.end(), {static_cast<double>(level), r.h, r.error, r.gradient_error});
        out.flush();
      }
      out.write(group + "/convergence", table, {static_cast<hsize_t>(s.levels.size()), 4});
      out.flush();
    }
    std::printf("wrote %s\n", s.output.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activesurf-flow: %s\n", e.what());
    return 1;
  }
}
