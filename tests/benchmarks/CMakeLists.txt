# Benchmarks print their figures; they are not tests (no timing is ever asserted).
add_executable(bench_geometry bench_geometry.cpp)
target_link_libraries(bench_geometry PRIVATE activesurf_geometry activesurf_warnings)

add_executable(bench_assembly bench_assembly.cpp)
target_link_libraries(bench_assembly PRIVATE activesurf_assembly activesurf_warnings)

add_executable(bench_adhesion bench_adhesion.cpp)
target_link_libraries(bench_adhesion PRIVATE activesurf_assembly activesurf_warnings)

add_executable(bench_linear_solvers bench_linear_solvers.cpp)
target_link_libraries(bench_linear_solvers PRIVATE activesurf_assembly activesurf_warnings)

# Under mpirun: mpirun -np N bench_distributed yaml/sheet_6x6.yaml
add_executable(bench_distributed bench_distributed.cpp)
target_link_libraries(bench_distributed PRIVATE activesurf_simulation activesurf_warnings)

add_executable(bench_remesh bench_remesh.cpp)
target_link_libraries(bench_remesh PRIVATE activesurf_geometry activesurf_warnings)
