include(GoogleTest)

# activesurf_test(name sources... [COST c]): COST makes ctest start long tests first.
function(activesurf_test name)
  cmake_parse_arguments(T "" "COST" "" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE activesurf_geometry activesurf_io GTest::gtest_main activesurf_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(T_COST)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES COST ${T_COST})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

activesurf_test(test_mesh
  unit/mesh/test_triangle_mesh.cpp
  unit/mesh/test_mesh_validation.cpp
  unit/mesh/test_mesh_quality.cpp)
activesurf_test(test_subdivision
  unit/subdivision/test_quadrature.cpp
  unit/subdivision/test_box_spline.cpp
  unit/subdivision/test_loop_patch.cpp)
activesurf_test(test_geometry
  unit/geometry/test_surface_point.cpp
  unit/geometry/test_contact_search.cpp
  unit/geometry/test_surface_intersections.cpp
  unit/geometry/test_shape_speed.cpp
  unit/geometry/test_remesh.cpp
  verification/test_sphere_convergence.cpp)
target_link_libraries(test_geometry PRIVATE activesurf_studies)
activesurf_test(test_io unit/io/test_config_reader.cpp unit/io/test_trajectory_file.cpp)
activesurf_test(test_model unit/model/test_energy_terms.cpp unit/model/test_dissipation_terms.cpp
  unit/model/test_spherical_harmonics.cpp unit/model/test_adhesion.cpp)
target_link_libraries(test_model PRIVATE activesurf_model)


add_subdirectory(benchmarks)

# Python post-processing tests run under ctest too.
add_test(NAME python_postproc
  COMMAND ${Python3_EXECUTABLE} -m pytest -q ${PROJECT_SOURCE_DIR}/postproc/tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python_postproc PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# Driver behaviour on bad input: a one-line error and a non-zero exit.
add_test(NAME drivers_command_line
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regression/check_command_line.py
          $<TARGET_FILE:activesurf-geometry> $<TARGET_FILE:activesurf-flow> $<TARGET_FILE:activesurf-run>
          $<TARGET_FILE:activesurf-workprecision>)
add_test(NAME driver_geometry_bad_input
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regression/check_bad_input.py geometry
          $<TARGET_FILE:activesurf-geometry>)
add_test(NAME driver_flow_bad_input
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regression/check_bad_input.py flow
          $<TARGET_FILE:activesurf-flow>)
add_test(NAME driver_flow_end_to_end
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regression/check_flow_driver.py
          $<TARGET_FILE:activesurf-flow> ${PROJECT_SOURCE_DIR}/postproc)

if(TARGET activesurf_opensubdiv)
  activesurf_test(test_opensubdiv_crosscheck verification/test_opensubdiv_crosscheck.cpp)
  target_link_libraries(test_opensubdiv_crosscheck PRIVATE activesurf_opensubdiv)
endif()

activesurf_test(test_assembly unit/assembly/test_mechanics_system.cpp unit/assembly/test_adhesion_system.cpp
  unit/assembly/test_linear_solvers.cpp unit/assembly/test_cell_layout.cpp unit/assembly/test_sphere_energy_fit.cpp
  unit/assembly/test_suitesparse_memory.cpp)
target_link_libraries(test_assembly PRIVATE activesurf_assembly)
activesurf_test(test_sphere_flow verification/test_sphere_flow.cpp)
target_link_libraries(test_sphere_flow PRIVATE activesurf_studies)
activesurf_test(test_integrators unit/integrators/test_ida_relaxation.cpp unit/integrators/test_euler.cpp
  unit/integrators/test_shared_terms.cpp unit/integrators/test_linear_solver_choice.cpp)
target_link_libraries(test_integrators PRIVATE activesurf_integrators)
activesurf_test(test_simulation unit/simulation/test_restart.cpp unit/simulation/test_xdmf_writer.cpp
  unit/simulation/test_scenario_size.cpp unit/simulation/test_growth.cpp unit/simulation/test_division_run.cpp
  unit/simulation/test_remeshing_event.cpp
  unit/simulation/test_event_interface.cpp
  unit/simulation/test_term_registry.cpp
  unit/simulation/test_run_failures.cpp
  unit/simulation/test_initial_perturbation.cpp
  unit/simulation/test_rest_criterion.cpp
  unit/simulation/test_scenario_sphere_fit.cpp)
target_link_libraries(test_simulation PRIVATE activesurf_simulation)
activesurf_test(test_doublet verification/test_doublet.cpp COST 1000)  # ~2.5 min
target_link_libraries(test_doublet PRIVATE activesurf_simulation)
# The Python reader on a file the C++ writer wrote: every column (reference_trajectory.hpp).
add_executable(write_reference_trajectory support/write_reference_trajectory.cpp)
target_link_libraries(write_reference_trajectory PRIVATE activesurf_io activesurf_warnings)
target_include_directories(write_reference_trajectory PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME reference_trajectory_written
  COMMAND write_reference_trajectory ${CMAKE_CURRENT_BINARY_DIR}/reference_trajectory.h5)
set_tests_properties(reference_trajectory_written PROPERTIES FIXTURES_SETUP reference_trajectory)
add_test(NAME python_reader_every_column
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regression/check_python_reader.py
          ${CMAKE_CURRENT_BINARY_DIR}/reference_trajectory.h5 ${PROJECT_SOURCE_DIR}/postproc)
set_tests_properties(python_reader_every_column PROPERTIES FIXTURES_REQUIRED reference_trajectory)
# activesurf-plot installed with pip, drawing from the same file (the drawn data checked).
add_test(NAME python_plot_command
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regression/check_plot_command.py
          ${CMAKE_CURRENT_BINARY_DIR}/reference_trajectory.h5 ${PROJECT_SOURCE_DIR}/postproc)
set_tests_properties(python_plot_command PROPERTIES FIXTURES_REQUIRED reference_trajectory)
add_test(NAME driver_run_end_to_end
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regression/check_run_driver.py
          $<TARGET_FILE:activesurf-run> ${PROJECT_SOURCE_DIR}/postproc)
# kill -9 at 13 moments of a growing run watched by a polling reader: frames readable,
# restarts exact (~2 min).
add_test(NAME driver_run_killed_growth
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regression/check_kill_growth.py
          $<TARGET_FILE:activesurf-run> ${PROJECT_SOURCE_DIR}/postproc)
set_tests_properties(driver_run_killed_growth PROPERTIES COST 600 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
add_library(never_returning_dgemm SHARED support/never_returning_dgemm.c)
add_test(NAME driver_blas_runtime
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regression/check_blas_runtime.py
          $<TARGET_FILE:activesurf-run> ${ACTIVESURF_BLAS} /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}
          $<TARGET_FILE:never_returning_dgemm>)
activesurf_test(test_events unit/events/test_reparametrisation.cpp unit/events/test_division.cpp)
target_link_libraries(test_events PRIVATE activesurf_events)

# Distributed cells (MPI): the same tests on 1, 2 and 3 ranks (oversubscribed on 2 cores;
# CI runs as root, which Open MPI refuses unless told). Label mpi: scripts/run-sanitizers.sh
# runs these with full unwinding, to tell Open MPI's exit-time allocations from ours.
# activesurf_mpi_test(name library sources...): tests name_np1..3 of executable test_<name>.
function(activesurf_mpi_test name library)
  add_executable(test_${name} ${ARGN} support/mpi_gtest_main.cpp)
  target_link_libraries(test_${name} PRIVATE ${library} GTest::gtest activesurf_warnings)
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(ranks 1 2 3)
    add_test(NAME ${name}_np${ranks}
      COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks} $<TARGET_FILE:test_${name}>)
    set_tests_properties(${name}_np${ranks} PROPERTIES
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1"
      PROCESSORS ${ranks} LABELS mpi)
  endforeach()
endfunction()
activesurf_mpi_test(distributed_system activesurf_parallel parallel/test_distributed_system.cpp
  parallel/test_distributed_ida.cpp parallel/test_distributed_euler.cpp)
target_link_libraries(test_distributed_system PRIVATE activesurf_geometry)
# The events' per-cell work by each cell's owner (OwnersCompute).
activesurf_mpi_test(distributed_events activesurf_simulation parallel/test_distributed_events.cpp)
# activesurf-run under mpirun: 1 (--distributed), 2 and 3 ranks equal the serial run; a
# 2-rank run restarts on 1 and 3 ranks (~75 s).
add_test(NAME driver_run_mpi
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regression/check_mpi_run.py
          $<TARGET_FILE:activesurf-run> ${PROJECT_SOURCE_DIR}/postproc ${MPIEXEC_EXECUTABLE})
set_tests_properties(driver_run_mpi PROPERTIES
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;PYTHONDONTWRITEBYTECODE=1"
  PROCESSORS 2 COST 500 LABELS mpi)

# The installed package and a program of one's own built against it (examples/custom_term).
add_test(NAME installed_package
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regression/check_installed_package.py
          ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/postproc)
set_tests_properties(installed_package PROPERTIES COST 500 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# Every shipped activesurf-run scenario passes its own --check (the sphere_* files are the
# flow and geometry drivers'): a key renamed in the code, or a value made invalid, fails here.
file(GLOB shipped_scenarios ${PROJECT_SOURCE_DIR}/yaml/*.yaml)
list(FILTER shipped_scenarios EXCLUDE REGEX "/sphere_[a-z]+\\.yaml$")
foreach(scenario ${shipped_scenarios})
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME shipped_scenario_${name} COMMAND $<TARGET_FILE:activesurf-run> ${scenario} --check)
endforeach()

# activesurf-sweep: grid, physics of the rows, failing run, rerun without work, resume after
# kill -9, bad sweeps, the shipped sweep files valid (~45 s).
file(GLOB shipped_sweeps ${PROJECT_SOURCE_DIR}/yaml/sweeps/*.yaml)
add_test(NAME sweep_command
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regression/check_sweep.py
          ${PROJECT_BINARY_DIR}/drivers/activesurf-sweep ${PROJECT_SOURCE_DIR}/postproc ${shipped_sweeps})
set_tests_properties(sweep_command PROPERTIES COST 300 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
