// Geometry report: convergence of a fitted Loop sphere (area, volume, mean curvature) over
// icosphere levels. Usage: activesurf-geometry SCENARIO.yaml (--help for more)
#include <cstdio>
#include <exception>
#include <string>

#include "app/command_line.hpp"
#include "studies/sphere_convergence.hpp"
#include "io/config_reader.hpp"

using namespace activesurf;

int main(int argc, char** argv) {
  CLI::App app("Convergence of a fitted Loop sphere's area, volume and mean curvature over icosphere levels.",
               "activesurf-geometry");
  std::string file;
  app.add_option("scenario", file, "YAML with radius, levels, quadrature_points (docs/user-guide.md)")->required();
  app.footer("Exit codes: 0 done, 1 bad input, 2 bad command line.");
  if (const auto code = parse_command_line(app, argc, argv)) return *code;
  try {
    ConfigSection cfg = load_config(file);
    const double radius = cfg.require_positive("radius");
    const auto levels = cfg.require<std::vector<int>>("levels");
    const int points = cfg.get<int>("quadrature_points", 6);
    cfg.finish();
    for (int l : levels)
      if (l < 1 || l > 7) cfg.fail("levels", "each level must be in [1, 7], got " + std::to_string(l));
    QuadratureRule rule;
    try {
      rule = triangle_rule(points);
    } catch (const std::invalid_argument& e) {
      cfg.fail("quadrature_points", e.what());
    }

    std::printf("Fitted Loop sphere, radius %g, %d-point quadrature (errors relative)\n", radius, points);
    std::printf("%5s %8s %10s %10s %10s %10s %10s %10s %6s %6s %6s %6s\n", "level", "N_v", "h/R",
                "area", "volume", "int H dS", "H (L2)", "H (max)", "p_A", "p_V", "p_intH", "p_HL2");
    std::vector<double> h, ea, ev, et, eh;
    for (int l : levels) {
      const FittedSphereErrors r = fitted_sphere_errors(l, radius, rule);
      h.push_back(r.h), ea.push_back(r.area_error), ev.push_back(r.volume_error),
          et.push_back(r.total_curvature_error), eh.push_back(r.curvature_l2_error);
      std::printf("%5d %8d %10.4e %10.3e %10.3e %10.3e %10.3e %10.3e", l, r.num_vertices, r.h / radius,
                  r.area_error, r.volume_error, r.total_curvature_error, r.curvature_l2_error,
                  r.curvature_max_error);
      if (h.size() < 2) {
        std::printf(" %6s %6s %6s %6s\n", "-", "-", "-", "-");
        continue;
      }
      for (const auto* e : {&ea, &ev, &et, &eh}) std::printf(" %6.2f", observed_orders(h, *e).back());
      std::printf("\n");
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activesurf-geometry: %s\n", e.what());
    return 1;
  }
}
