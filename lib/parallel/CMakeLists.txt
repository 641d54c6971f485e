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
# PETSc's preconditioners (OwnedBlocks::petsc), optional: built when the machine has PETSc
# (Debian libpetsc-real-dev; not installed by scripts/setup.sh, docs/performance.md, PETSc).
option(ACTIVESURF_WITH_PETSC "Build the PETSc preconditioner when PETSc is found" ON)
if(ACTIVESURF_WITH_PETSC)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(PETSC QUIET petsc)
  endif()
endif()
if(PETSC_FOUND)
  target_sources(activesurf_parallel PRIVATE petsc_preconditioner.cpp)
  target_include_directories(activesurf_parallel SYSTEM PRIVATE ${PETSC_INCLUDE_DIRS})
  target_link_libraries(activesurf_parallel PRIVATE ${PETSC_LINK_LIBRARIES})
  message(STATUS "activesurf: PETSc ${PETSC_VERSION} found: distributed_preconditioner: petsc available")
else()
  target_sources(activesurf_parallel PRIVATE petsc_preconditioner_absent.cpp)
endif()
