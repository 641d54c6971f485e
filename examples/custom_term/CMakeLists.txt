# A program of one's own on the installed activesurf: configure with the install prefix on
# CMAKE_PREFIX_PATH (README.md here), e.g.
#   cmake -S examples/custom_term -B build-example -DCMAKE_PREFIX_PATH=$HOME/activesurf
cmake_minimum_required(VERSION 3.20)
project(custom_term LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(activesurf REQUIRED)

add_executable(cell-in-medium main.cpp)
target_link_libraries(cell-in-medium PRIVATE activesurf::activesurf)

add_executable(check-external-pressure check_jacobian.cpp)
target_link_libraries(check-external-pressure PRIVATE activesurf::activesurf)
