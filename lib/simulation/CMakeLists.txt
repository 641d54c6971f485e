# The top layer: scenarios, the run loop and its output.
add_library(activesurf_simulation
  initial_perturbation.cpp
  rest_criterion.cpp
  founding_population.cpp
  frames.cpp
  owners_compute.cpp
  restart_cells.cpp
  scenario.cpp
  term_registry.cpp
  simulation.cpp
  xdmf_writer.cpp)
target_link_libraries(activesurf_simulation
  PUBLIC activesurf_parallel activesurf_events activesurf_io
  PRIVATE $<BUILD_INTERFACE:activesurf_warnings>)
