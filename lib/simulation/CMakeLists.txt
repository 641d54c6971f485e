# The top layer: scenarios, the run loop and its output.
add_library(activesurf_simulation
  restart_cells.cpp
  scenario.cpp
  simulation.cpp
  xdmf_writer.cpp
  work_precision.cpp)
target_link_libraries(activesurf_simulation
  PUBLIC activesurf_parallel activesurf_events activesurf_io
  PRIVATE activesurf_warnings)
target_compile_definitions(activesurf_simulation PRIVATE ACTIVESURF_VERSION="${PROJECT_VERSION}")
