// Adaptive (IDA) against fixed-step (semi-implicit Euler) integration of one scenario:
// errors against a tight-tolerance IDA reference, and what each costs.
// Usage: activesurf-workprecision SCENARIO.yaml [--set key=value ...] [--tolerances 1e-3,1e-4,...]
//          [--time-steps 0.1,0.05,...] [--reference 1e-10] [--output FILE.h5] [--force] (--help for more)
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "app/blas_startup.hpp"
#include "app/command_line.hpp"
#include "io/hdf5_file.hpp"
#include "io/output_file.hpp"
#include "io/text_parse.hpp"
#include "studies/work_precision.hpp"

using namespace activesurf;

namespace {

std::vector<double> number_list(const std::string& option, const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    out.push_back(parse_number(item, option));
    if (!(out.back() > 0)) throw std::runtime_error(option + ": values must be positive");
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  configure_blas_or_exit("activesurf-workprecision", argv);
  CLI::App app("Adaptive (IDA) against fixed-step (semi-implicit Euler) integration of one scenario: errors "
               "against a tight-tolerance IDA reference, and what each costs.", "activesurf-workprecision");
  std::string file, output = "work_precision.h5", tolerances = "1e-3,1e-4,1e-5,1e-6,1e-7",
                    steps = "0.2,0.1,0.05,0.025,0.0125", reference_text = "1e-10";
  std::vector<std::string> overrides;
  bool force = false;
  app.add_option("scenario", file, "the scenario (YAML, docs/yaml-reference.md)")->required();
  app.add_option("--set", overrides, "override a value, key.path=value (repeatable)")->take_all()->allow_extra_args(false);
  app.add_option("--tolerances", tolerances, "IDA relative tolerances, comma-separated")->capture_default_str();
  app.add_option("--time-steps", steps, "Euler time steps, comma-separated")->capture_default_str();
  app.add_option("--reference", reference_text, "relative tolerance of the IDA reference run")->capture_default_str();
  app.add_option("--output", output, "HDF5 table of the study")->capture_default_str()->check(non_empty_path);
  app.add_flag("--force", force, "replace an existing output file (never the scenario)");
  app.footer("Exit codes: 0 done, 1 bad input, 2 bad command line.");
  add_version_flag(app);
  if (const auto code = parse_command_line(app, argc, argv)) return *code;
  try {
    const std::vector<double> tols = number_list("--tolerances", tolerances), dts = number_list("--time-steps", steps);
    const double reference = number_list("--reference", reference_text).at(0);
    check_output_file(output, {file}, force);
    const Scenario scenario = read_scenario(file, overrides);
    const WorkPrecisionStudy study = run_work_precision(scenario, tols, dts, reference);

    std::printf("reference: IDA rtol %.0e; errors are max |X - X_ref| over control points\n", reference);
    std::printf("%-6s %10s %12s %12s %12s %9s %7s %8s %8s %8s\n", "method", "rtol/dt", "final err", "traj err",
                "P err", "wall [s]", "steps", "res ev", "jac ev", "factor");
    std::vector<double> table;
    for (const auto& p : study.points) {
      std::printf("%-6s %10.3g %12.3e %12.3e %12.3e %9.3f %7ld %8ld %8ld %8ld\n", p.method.c_str(), p.parameter,
                  p.final_error, p.trajectory_error, p.pressure_error, p.wall_seconds, p.stats.steps,
                  p.stats.residual_evaluations, p.stats.jacobian_evaluations, p.stats.linear_setups);
      if (!p.failure.empty()) std::printf("       failed: %s\n", p.failure.c_str());
      table.insert(table.end(), {p.method == "ida" ? 0.0 : 1.0, p.parameter, p.final_error, p.trajectory_error,
                                 p.pressure_error, p.wall_seconds, double(p.stats.steps),
                                 double(p.stats.residual_evaluations), double(p.stats.jacobian_evaluations),
                                 double(p.stats.linear_setups)});
    }
    Hdf5File out = Hdf5File::create(output);
    out.write("/work_precision", table, {static_cast<hsize_t>(study.points.size()), 10});
    out.attribute("/work_precision", "columns",
                  "method (0 ida, 1 euler), rtol or dt, final error, trajectory error, pressure error, wall seconds, "
                  "steps, residual evaluations, Jacobian evaluations, factorisations (errors and wall NaN: the "
                  "run failed)");
    out.attribute("/", "scenario", scenario.resolved);
    out.attribute("/", "reference_tolerance", reference);
    std::printf("wrote %s\n", output.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activesurf-workprecision: %s\n", e.what());
    return 1;
  }
}
