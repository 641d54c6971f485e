// activesurf-run as a library function (app/run_program.hpp); drivers/run.cpp calls it.
#include <mpi.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "app/blas_startup.hpp"
#include "app/command_line.hpp"
#include "app/run_program.hpp"
#include "io/text_parse.hpp"
#include "io/trajectory_file.hpp"
#include "parallel/mpi_check.hpp"
#include "simulation/simulation.hpp"
#include "simulation/xdmf_writer.hpp"

namespace activesurf {
namespace {

std::string preconditioner_description(const LinearSolverOptions& options) {
  switch (options.distributed_blocks) {
    case OwnedBlocks::rank: return "each rank's block";
    case OwnedBlocks::cells: return "each cell's block";
    case OwnedBlocks::overlap: return "each cell's block with one layer of overlap";
    case OwnedBlocks::petsc: {
      const char* env = std::getenv("PETSC_OPTIONS");
      return "PETSc's \"" + options.petsc_options + "\"" +
             (env && *env ? std::string(", then PETSC_OPTIONS \"") + env + "\"" : std::string());
    }
  }
  return "?";
}

struct RestartSource {
  std::string path;
  int frame = -1;  // negative counts from the end
};

// FILE.h5[:frame]; the frame must be a whole integer ("1.5" or "1e1" are refused).
RestartSource parse_restart(const std::string& text) {
  RestartSource r{text, -1};
  if (const auto colon = text.rfind(':'); colon != std::string::npos) {
    r.path = text.substr(0, colon);
    r.frame = parse_integer(text.substr(colon + 1), "--restart " + text + ": the frame after ':'");
  }
  return r;
}

// Started by an MPI launcher (Open MPI, PMIx or PMI based)?
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

// MPI for the whole run when it is used: initialised before anything else, finalised on
// every way out of main.
struct MpiSession {
  bool active = false;
  int rank = 0, size = 1;
  // A failure (only under MPI_ERRORS_RETURN: the default handler aborts) is one line, exit 1.
  void start(int* argc, char*** argv, const std::string& program) {
    try {
      check_mpi(MPI_Init(argc, argv), "MPI_Init");
      active = true;
      check_mpi(MPI_Comm_rank(MPI_COMM_WORLD, &rank), "MPI_Comm_rank");
      check_mpi(MPI_Comm_size(MPI_COMM_WORLD, &size), "MPI_Comm_size");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
      std::exit(1);
    }
  }
  ~MpiSession() {
    if (active) MPI_Finalize();  // on the way out: nothing left to report a failure to
  }
};

int run(int argc, char** argv, MpiSession& mpi, const std::string& program,
        const std::function<void(Simulation&)>& prepare) {
  CLI::App app("Simulates a scenario of interacting active surfaces and writes an HDF5 trajectory "
               "with an XDMF sidecar.", program);
  std::string scenario_file, output, restart;
  std::vector<std::string> overrides;
  bool force = false, distributed = false, check_only = false;
  app.add_option("scenario", scenario_file, "the scenario (YAML, docs/yaml-reference.md)")->required();
  app.add_option("--set", overrides, "override a value, key.path=value (repeatable)")->take_all()->allow_extra_args(false);
  app.add_option("--output", output, "trajectory file, replacing the scenario's 'output'")->check(non_empty_path);
  app.add_option("--restart", restart, "continue from frame N (default: the last) of an earlier run, FILE.h5[:N]")
      ->check(non_empty_path);
  app.add_flag("--force", force, "replace an existing output file (never an input file)");
  app.add_flag("--check", check_only,
               "validate the scenario, the overrides, the output path and the restart file, print 'ok' and exit "
               "(0, or 1 naming what is wrong) without running");
  app.add_flag("--distributed", distributed,
               "integrate with the cells distributed over MPI ranks even on one rank (automatic under mpirun -np N > 1)");
  app.footer("Exit codes: 0 done (t_end or at rest), 1 bad input, 2 bad command line, 3 solver failure, "
             "4 surfaces intersect, 5 output could not be written (earlier frames kept).");
  // A file-size limit (ulimit -f) then fails the write with EFBIG, which is reported and
  // exits 5 with the earlier frames intact, instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  add_version_flag(app);
  if (const auto code = parse_command_line(app, argc, argv)) return *code;
  if (distributed && !mpi.active) mpi.start(&argc, &argv, program);
  // Only rank 0 speaks; the others' stdout and stderr would repeat it.
  if (mpi.rank != 0) {
    std::fclose(stdout);
    std::freopen("/dev/null", "w", stderr);
  }
  try {
    Scenario scenario = read_scenario(scenario_file, overrides);
    if (!output.empty()) scenario.output = output;
    const RestartSource source = restart.empty() ? RestartSource{} : parse_restart(restart);
    check_trajectory_output(scenario.output, {scenario_file, source.path}, force);
    if (check_only) {
      if (!restart.empty()) trajectory_frame_count(source.path);  // throws naming the file
      std::printf("ok\n");
      return 0;
    }
    // Fine meshes take minutes to set up and factorise: say so before going quiet.
    if (const double gb = estimated_memory_gb(scenario); gb > 1.0) {
      const double physical = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE)) / 1e9;
      // The estimate is the cells' own; adhesion's contact blocks multiply it (measured: 4.7x
      // for the level-2 6x6 sheet, and each rank of a distributed run needs about as much).
      const bool adhering = scenario.adhesion_depth > 0 && scenario.cells.size() > 1;
      std::fprintf(stderr, "%s: %ld unknowns: expect ~%.1f GB of memory%s%s; setting up, which takes a while\n",
                   program.c_str(), scenario_unknowns(scenario), gb,
                   adhering ? " for the cells alone, several times that with their contacts (docs/performance.md, Memory)" : "",
                   gb > physical ? (" (more than this machine's " + std::to_string(int(physical)) + " GB)").c_str() : "");
    }
    Simulation sim(scenario);
    if (mpi.size > 1 || distributed) sim.distribute_over(MPI_COMM_WORLD);
    if (prepare) prepare(sim);
    for (const auto& w : sim.warnings()) std::fprintf(stderr, "%s: warning: %s\n", program.c_str(), w.c_str());
    if (!restart.empty()) sim.restart_from(source.path, source.frame);
    const bool tty = mpi.rank == 0 && isatty(fileno(stderr));
    const auto t0 = std::chrono::steady_clock::now();
    // Events are printed as the run reaches them (in time order, flushed at every frame), so
    // a long run's log shows where it is.
    std::size_t printed = 0;
    auto print_new_events = [&] {
      const auto& log = sim.event_log();
      if (tty && printed < log.size()) std::fprintf(stderr, "\n");
      for (; printed < log.size(); ++printed) std::printf("%s\n", log[printed].description.c_str());
      std::fflush(stdout);
    };
    // On a terminal one line, rewritten at every frame; into a file (a sweep's log, a batch
    // job's output) a line per frame, so that a long run's log says how far it got and when.
    const Simulation::Outcome outcome = sim.run([&](const Simulation::Progress& p) {
      print_new_events();
      if (mpi.rank != 0) return;
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double eta = p.time > 0 ? wall * (p.t_end - p.time) / p.time : 0;
      if (tty) {
        std::fprintf(stderr, "\rt = %-10.4g of %-10.4g steps %-8ld ETA %6.0f s", p.time, p.t_end, p.steps, eta);
      } else {
        std::printf("frame at t = %g of %g: %ld steps, %.0f s\n", p.time, p.t_end, p.steps, wall);
        std::fflush(stdout);
      }
    });
    if (tty) std::fprintf(stderr, "\n");
    print_new_events();
    const bool done = outcome.status == Simulation::Outcome::reached_end || outcome.status == Simulation::Outcome::equilibrium;
    if (done) std::printf("%s\n", outcome.message.c_str());
    else std::fprintf(stderr, "%s: %s\n", program.c_str(), outcome.message.c_str());
    std::printf("%s\n", sim.statistics().summary().c_str());
    std::printf("%s\n", current_blas().describe().c_str());
    const std::string solver =
        mpi.size > 1 || distributed
            ? "distributed over " + std::to_string(mpi.size) + " rank(s), GMRES preconditioned by " +
                  preconditioner_description(scenario.ida.linear_solver) + ", cells moved " +
                  std::to_string(sim.repartitions()) + " times as the contacts changed"
            : "linear solver: " + linear_solver_name(resolve_linear_solver(scenario.ida.linear_solver, sim.system().size())) +
                  (scenario.ida.linear_solver.krylov_overlap > 0
                       ? ", cell blocks with " + std::to_string(scenario.ida.linear_solver.krylov_overlap) + " layer(s) of overlap"
                       : "");
    if (sim.system().has_adhesion())
      std::printf("contact list searched %ld times, sparsity pattern built %d times (%s)\n", sim.system().contact_builds(),
                  sim.system().pattern_version(), solver.c_str());
    else if (mpi.size > 1 || distributed)
      std::printf("%s\n", solver.c_str());
    switch (outcome.status) {
      case Simulation::Outcome::solver_failure: return 3;
      case Simulation::Outcome::surfaces_intersect: return 4;
      case Simulation::Outcome::output_failure: return 5;
      default: std::printf("wrote %s\n", scenario.output.c_str()); return 0;
    }
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: out of memory while setting up (see the estimate with a finer mesh)\n", program.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
    return 1;
  }
}

}  // namespace

int run_program(int argc, char** argv, const std::string& program, const std::function<void(Simulation&)>& prepare) {
  configure_blas_or_exit(program, argv);
  MpiSession mpi;
  if (launched_by_mpi()) mpi.start(&argc, &argv, program);
  return run(argc, argv, mpi, program, prepare);
}

}  // namespace activesurf
