add_library(activesurf_integrators
  ida_integrator.cpp)
target_link_libraries(activesurf_integrators
  PUBLIC activesurf_assembly SUNDIALS::ida
  PRIVATE activesurf_warnings)
