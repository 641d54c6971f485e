// Writes the reference trajectory (reference_trajectory.hpp) to the path given, for the
// Python reader's test (ctest runs this first, as a fixture).
#include <cstdio>
#include <exception>

#include "support/reference_trajectory.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s FILE.h5\n", argv[0]);
    return 2;
  }
  try {
    activesurf::reference_trajectory::write(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
