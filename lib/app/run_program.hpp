#pragma once
#include <functional>
#include <string>

namespace activesurf {

class Simulation;

// The whole of activesurf-run as a function, so a program of one's own that registers terms
// (simulation/term_registry.hpp) is the same command with them:
//   int main(int argc, char** argv) { register_term(...); return run_program(argc, argv, "my-run"); }
// `program` names it in --help, --version and every message. Call it first thing in main:
// it sets the BLAS thread policy (which may restart the program once, app/blas_startup.hpp)
// and MPI (under mpirun, or with --distributed). Returns the exit code (--help lists them).
// `prepare`, when given, is called with the simulation once it is set up and before it runs
// (or restarts): the place to add events of one's own (Simulation::add_event).
int run_program(int argc, char** argv, const std::string& program,
                const std::function<void(Simulation&)>& prepare = {});

}  // namespace activesurf
