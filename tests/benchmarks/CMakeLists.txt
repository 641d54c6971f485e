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

# The remeshing event's nets (and a division's) for the cells of a run's frame:
#   bench_remesh_frame RUN.h5 FRAME LEVEL [CELL NX NY NZ SEPARATION]
add_executable(bench_remesh_frame bench_remesh_frame.cpp)
target_link_libraries(bench_remesh_frame PRIVATE activesurf_events activesurf_warnings)

# The events' per-cell work by owner: mpirun -np N bench_distributed_events yaml/sheet_6x6.yaml
add_executable(bench_distributed_events bench_distributed_events.cpp)
target_link_libraries(bench_distributed_events PRIVATE activesurf_simulation activesurf_warnings)

# A frame's gather on rank 0 and its write (gather or parallel HDF5):
#   mpirun -np N bench_frame_output RUN.h5 FRAME [OUT.h5]
add_executable(bench_frame_output bench_frame_output.cpp)
target_link_libraries(bench_frame_output PRIVATE activesurf_simulation activesurf_warnings)
