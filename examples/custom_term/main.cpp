// cell-in-medium: activesurf-run with one more model term, the medium's pressure
// (external_pressure.hpp), available to scenarios as
//   terms: [{type: external_pressure, pressure: 0.5}]
// Same command line, options and exit codes as activesurf-run (--help).
#include "app/run_program.hpp"
#include "external_pressure.hpp"

int main(int argc, char** argv) {
  register_external_pressure();
  return activesurf::run_program(argc, argv, "cell-in-medium");
}
