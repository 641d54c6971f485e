
add_executable(activesurf-geometry geometry_report.cpp)
target_link_libraries(activesurf-geometry PRIVATE activesurf_studies CLI11::CLI11 activesurf_warnings)

add_executable(activesurf-flow sphere_flow.cpp)
target_link_libraries(activesurf-flow PRIVATE activesurf_studies CLI11::CLI11 activesurf_warnings)

add_executable(activesurf-run run.cpp)
target_link_libraries(activesurf-run PRIVATE activesurf_app activesurf_warnings)

add_executable(activesurf-workprecision work_precision.cpp)
target_link_libraries(activesurf-workprecision PRIVATE activesurf_studies CLI11::CLI11 activesurf_warnings)
