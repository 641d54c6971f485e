// Runs a scenario. Usage:
//   activesurf-run SCENARIO.yaml [--set key.path=value ...] [--output FILE.h5] [--restart FILE.h5[:frame]]
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "simulation/simulation.hpp"

using namespace activesurf;

namespace {

[[noreturn]] void usage(const char* self, const std::string& problem) {
  std::fprintf(stderr, "activesurf-run: %s\nusage: %s SCENARIO.yaml [--set key.path=value ...] [--output FILE.h5] "
               "[--restart FILE.h5[:frame]]\n", problem.c_str(), self);
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_file, output, restart;
  std::vector<std::string> overrides;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(argv[0], a + " needs a value");
      return argv[++i];
    };
    if (a == "--set") overrides.push_back(value());
    else if (a == "--output") output = value();
    else if (a == "--restart") restart = value();
    else if (!a.empty() && a[0] == '-') usage(argv[0], "unknown option " + a);
    else if (scenario_file.empty()) scenario_file = a;
    else usage(argv[0], "more than one scenario file");
  }
  if (scenario_file.empty()) usage(argv[0], "no scenario file");
  try {
    Scenario scenario = read_scenario(scenario_file, overrides);
    if (!output.empty()) scenario.output = output;
    Simulation sim(scenario);
    for (const auto& w : sim.warnings()) std::fprintf(stderr, "activesurf-run: warning: %s\n", w.c_str());
    if (!restart.empty()) {
      int frame = -1;
      std::string path = restart;
      if (const auto colon = restart.rfind(':'); colon != std::string::npos) {
        path = restart.substr(0, colon);
        try {
          frame = std::stoi(restart.substr(colon + 1));
        } catch (const std::exception&) {
          throw std::runtime_error(restart + ": the frame after ':' must be an integer");
        }
      }
      sim.restart_from(path, frame);
    }
    const bool tty = isatty(fileno(stderr));
    const auto t0 = std::chrono::steady_clock::now();
    const Simulation::Outcome outcome = sim.run([&](const Simulation::Progress& p) {
      if (!tty) return;
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double eta = p.time > 0 ? wall * (p.t_end - p.time) / p.time : 0;
      std::fprintf(stderr, "\rt = %-10.4g of %-10.4g steps %-8ld ETA %6.0f s", p.time, p.t_end, p.steps, eta);
    });
    if (tty) std::fprintf(stderr, "\n");
    for (const auto& e : sim.events()) std::printf("%s\n", e.c_str());
    std::printf("%s\n%s\n", outcome.message.c_str(), sim.statistics().summary().c_str());
    if (sim.system().has_adhesion())
      std::printf("contact list searched %ld times, sparsity pattern built %d times (linear solver: %s)\n",
                  sim.system().contact_builds(), sim.system().pattern_version(),
                  linear_solver_name(resolve_linear_solver(scenario.ida.linear_solver, sim.system().size())).c_str());
    std::printf("wrote %s\n", scenario.output.c_str());
    switch (outcome.status) {
      case Simulation::Outcome::solver_failure: return 3;
      case Simulation::Outcome::surfaces_intersect: return 4;
      default: return 0;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activesurf-run: %s\n", e.what());
    return 1;
  }
}
