
add_executable(activesurf-geometry geometry_report.cpp)
target_link_libraries(activesurf-geometry PRIVATE activesurf_studies CLI11::CLI11 activesurf_warnings)

add_executable(activesurf-flow sphere_flow.cpp)
target_link_libraries(activesurf-flow PRIVATE activesurf_studies CLI11::CLI11 activesurf_warnings)

add_executable(activesurf-run run.cpp)
target_link_libraries(activesurf-run PRIVATE activesurf_app activesurf_warnings)

add_executable(activesurf-workprecision work_precision.cpp)
target_link_libraries(activesurf-workprecision PRIVATE activesurf_studies CLI11::CLI11 activesurf_warnings)

# activesurf-sweep is Python (its observables are the post-processing package's): a launcher
# next to activesurf-run, in the build tree and installed. The installed one finds the package
# and activesurf-run relative to itself, so the prefix can move.
set(sweep_python_path ${PROJECT_SOURCE_DIR}/postproc)
set(sweep_run_command $<TARGET_FILE:activesurf-run>)
configure_file(activesurf-sweep.in ${CMAKE_CURRENT_BINARY_DIR}/activesurf-sweep.generate @ONLY)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/activesurf-sweep
     INPUT ${CMAKE_CURRENT_BINARY_DIR}/activesurf-sweep.generate FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(sweep_python_path "\${here}/../${CMAKE_INSTALL_DATADIR}/activesurf/python")
set(sweep_run_command "\${here}/activesurf-run")
configure_file(activesurf-sweep.in ${CMAKE_CURRENT_BINARY_DIR}/installed/activesurf-sweep @ONLY)
