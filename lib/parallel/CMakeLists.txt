# Cells distributed over MPI ranks (docs/design.md §4): partition, ghost cells, the distributed
# residual and matrix products, IDA and the Euler reference on a parallel vector. Above assembly and integrators.
add_library(activesurf_parallel
  cell_partition.cpp
  distributed_system.cpp
  owned_preconditioner.cpp
  distributed_cell_schwarz.cpp
  distributed_support.cpp
  distributed_ida.cpp
  distributed_euler.cpp
  replicated_state_integrator.cpp)
target_link_libraries(activesurf_parallel
  PUBLIC activesurf_integrators MPI::MPI_C SUNDIALS::nvecparallel
  PRIVATE ${METIS_LIBRARY} $<BUILD_INTERFACE:activesurf_warnings>)
target_include_directories(activesurf_parallel PRIVATE ${METIS_INCLUDE_DIR})
# The C API from C++: without these, Open MPI's mpi.h pulls in its deprecated C++ bindings,
# which live in a library we do not link.
target_compile_definitions(activesurf_parallel PUBLIC OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
