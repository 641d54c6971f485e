// Runs a scenario: activesurf-run SCENARIO.yaml [--set key.path=value ...] [--output FILE.h5]
// [--restart FILE.h5[:frame]] [--force] [--distributed]; --help lists the options and the exit
// codes. Under mpirun with several ranks the cells are distributed (Simulation::distribute_over);
// rank 0 prints and writes, every rank returns the same exit code. The program is
// app/run_program.cpp, which a program with terms of its own calls too (docs/extending.md).
#include "app/run_program.hpp"

int main(int argc, char** argv) { return activesurf::run_program(argc, argv, "activesurf-run"); }
