add_library(activesurf_assembly
  cell_event_function.cpp
  sparse_pattern.cpp
  layout.cpp
  cell_pattern.cpp
  block_pattern.cpp
  cell_operator.cpp
  sparse_lu.cpp
  suitesparse_memory.cpp
  blas_runtime.cpp
  umfpack_linear_solver.cpp
  cell_block_factors.cpp
  overlapping_blocks.cpp
  block_krylov_solver.cpp
  linear_solvers.cpp
  mechanics_system.cpp
  flow_solve.cpp
  cell_factory.cpp
  sphere_energy_fit.cpp)
target_link_libraries(activesurf_assembly
  PUBLIC activesurf_model SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu SUNDIALS::sunlinsolspgmr SUNDIALS::nvecserial
  PRIVATE ${UMFPACK_LIBRARY} ${METIS_LIBRARY} activesurf_blas ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:activesurf_warnings>)
