# Programs as library functions: activesurf-run's body (run_program), which a program with
# terms of its own calls too, and the command-line conventions every driver shares.
add_library(activesurf_app run_program.cpp)
target_link_libraries(activesurf_app PUBLIC activesurf_simulation PRIVATE CLI11::CLI11 $<BUILD_INTERFACE:activesurf_warnings>)
