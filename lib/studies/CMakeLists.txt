# Verification studies, not production: the fitted-sphere geometry convergence, the analytic
# sphere flow and the flow error of the single-cell validation (paper Sec. 3.1), the
# work-precision study. Linked by their drivers and tests only; nothing in the other layers
# includes them.
add_library(activesurf_studies
  sphere_convergence.cpp
  sphere_flow_solution.cpp
  flow_error.cpp
  sphere_flow_study.cpp
  work_precision.cpp)
target_link_libraries(activesurf_studies PUBLIC activesurf_simulation PRIVATE $<BUILD_INTERFACE:activesurf_warnings>)
