# What happens to cells between integrator steps: the Event interface and the population it
# acts on, reparametrisation, remeshing, division and the contact list.
add_library(activesurf_events
  cell_cycles.cpp
  cell_population.cpp
  cell_spec.cpp
  cell_work.cpp
  contact_list_event.cpp
  division.cpp
  division_event.cpp
  material_points.cpp
  mesh_energy.cpp
  remeshing_event.cpp
  reparametrisation.cpp
  reparametrisation_event.cpp)
target_link_libraries(activesurf_events PUBLIC activesurf_assembly activesurf_io PRIVATE $<BUILD_INTERFACE:activesurf_warnings>)
