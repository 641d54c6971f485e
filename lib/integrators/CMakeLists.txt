add_library(activesurf_integrators
  integrator.cpp
  ida_integrator.cpp
  semi_implicit_euler.cpp)
target_link_libraries(activesurf_integrators
  PUBLIC activesurf_assembly SUNDIALS::ida SUNDIALS::kinsol
  PRIVATE $<BUILD_INTERFACE:activesurf_warnings>)
