add_library(activesurf_model
  energy_terms.cpp
  dissipation_terms.cpp
  incremental_dissipation.cpp
  spherical_harmonics.cpp
  adhesion_potential.cpp
  adhesion_term.cpp)
target_link_libraries(activesurf_model PUBLIC activesurf_geometry PRIVATE $<BUILD_INTERFACE:activesurf_warnings>)
