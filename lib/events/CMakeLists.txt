add_library(activesurf_events
  mesh_energy.cpp
  division.cpp
  reparametrisation.cpp)
target_link_libraries(activesurf_events PUBLIC activesurf_model PRIVATE activesurf_warnings)
