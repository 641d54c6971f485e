add_library(activesurf_assembly
  sparse_pattern.cpp
  layout.cpp
  cell_pattern.cpp
  block_pattern.cpp
  cell_operator.cpp
  mechanics_system.cpp
  flow_solve.cpp
  cell_factory.cpp
  flow_error.cpp
  sphere_flow_study.cpp)
target_link_libraries(activesurf_assembly
  PUBLIC activesurf_model SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu SUNDIALS::nvecserial
  PRIVATE activesurf_warnings)
