cmake_minimum_required(VERSION 3.20)
project(activesurf VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)

# Optimise for the CPU that builds (and runs) the code: the fixed-size assembly kernels and
# Eigen's products vectorise with its full instruction set (AVX-512 here: Jacobian assembly
# 1.9x faster, docs/performance.md). The feature set's hash goes into the command line so
# ccache never reuses objects built for another CPU. ACTIVESURF_NATIVE=OFF for portable binaries.
# The flag is a usage requirement (activesurf_cpu, linked by the lowest layers), not a
# directory option: a program built against the installed package must compile our headers
# for the same instruction set, or Eigen's fixed-size members get another alignment there.
option(ACTIVESURF_NATIVE "Optimise for the build machine's CPU (-march=native)" ON)
add_library(activesurf_cpu INTERFACE)
if(ACTIVESURF_NATIVE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -march=native -Q --help=target
                  OUTPUT_VARIABLE native_flags ERROR_QUIET RESULT_VARIABLE native_status)
  if(native_status EQUAL 0)
    string(MD5 native_hash "${native_flags}")
    target_compile_options(activesurf_cpu INTERFACE -march=native)
    target_compile_definitions(activesurf_cpu INTERFACE ACTIVESURF_TARGET_CPU="${native_hash}")
  endif()
endif()
configure_file(lib/version.hpp.in ${PROJECT_BINARY_DIR}/generated/version.hpp @ONLY)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Every dependency comes from Debian packages (see scripts/setup.sh).
find_package(SUNDIALS 6.4 REQUIRED
  COMPONENTS ida kinsol nvecserial nvecparallel sunmatrixsparse sunlinsolklu sunlinsolspgmr)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(MPI REQUIRED COMPONENTS C)
find_package(GTest REQUIRED)
find_package(nanoflann REQUIRED)
find_package(CLI11 REQUIRED)  # command lines of the drivers (header-only, libcli11-dev)
# Isotropic remeshing of a cell's limit surface (header-only, libcgal-dev; geometry/remesh.cpp).
find_package(CGAL 5.5 REQUIRED)
# UMFPACK (SuiteSparse) and METIS ship no CMake configs in Debian 12: located directly.
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
find_path(UMFPACK_INCLUDE_DIR suitesparse/umfpack.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
# The BLAS behind UMFPACK's fronts. Debian's alternatives pick one system-wide, and a fresh
# machine ends up with the multi-threaded OpenBLAS (pulled in by SuiteSparse's and PETSc's -dev
# packages, priority 100 over the serial build's 90). We pin the serial build into our own
# programs instead of changing the machine's choice: linked by path as direct dependencies of
# every executable, the three libraries are loaded from their folder (the executable's runpath)
# before UMFPACK asks for libblas.so.3, and the loader then reuses them by soname. The BLAS
# in use and its thread count are reported by `activesurf-run --version` (blas_runtime.hpp).
# ACTIVESURF_BLAS=system leaves the choice to the alternatives (any build; the programs still
# use one BLAS thread unless OPENBLAS_NUM_THREADS asks for more).
set(ACTIVESURF_BLAS "openblas-serial" CACHE STRING "BLAS for UMFPACK: openblas-serial (pinned) or system (the alternatives' choice)")
set_property(CACHE ACTIVESURF_BLAS PROPERTY STRINGS openblas-serial system)
add_library(activesurf_blas INTERFACE)
if(ACTIVESURF_BLAS STREQUAL "openblas-serial")
  set(serial_dir "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/openblas-serial")
  foreach(lib libblas.so.3 liblapack.so.3 libopenblas.so.0)
    if(NOT EXISTS "${serial_dir}/${lib}")
      message(FATAL_ERROR "ACTIVESURF_BLAS=openblas-serial: ${serial_dir}/${lib} is missing "
                          "(install libopenblas0-serial, or configure with -DACTIVESURF_BLAS=system)")
    endif()
  endforeach()
  # --no-as-needed: our code calls none of their symbols directly, yet they must be loaded first.
  target_link_libraries(activesurf_blas INTERFACE "-Wl,--push-state,--no-as-needed"
    "${serial_dir}/libblas.so.3" "${serial_dir}/liblapack.so.3" "${serial_dir}/libopenblas.so.0" "-Wl,--pop-state")
elseif(NOT ACTIVESURF_BLAS STREQUAL "system")
  message(FATAL_ERROR "ACTIVESURF_BLAS must be openblas-serial or system, not '${ACTIVESURF_BLAS}'")
endif()
# OpenSubdiv is used only as an independent cross-check of our own Loop evaluation.
# Debian 12's OpenSubdivConfig.cmake references static archives it does not ship, so the
# library is located directly.
find_library(OSD_CPU_LIBRARY osdCPU)
find_path(OSD_INCLUDE_DIR opensubdiv/bfr/surface.h)
if(OSD_CPU_LIBRARY AND OSD_INCLUDE_DIR)
  add_library(activesurf_opensubdiv INTERFACE)
  target_link_libraries(activesurf_opensubdiv INTERFACE ${OSD_CPU_LIBRARY})
  target_include_directories(activesurf_opensubdiv SYSTEM INTERFACE ${OSD_INCLUDE_DIR})
endif()
# Post-processing uses Debian's interpreter, which has h5py, numpy and matplotlib.
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Warnings on for our own targets only (not for third-party headers).
add_library(activesurf_warnings INTERFACE)
target_compile_options(activesurf_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
# GCC 12 flags its own AVX-512 intrinsics (the self-initialised _mm512_undefined_pd behind
# Eigen's reductions) as maybe-uninitialised: GCC bug 105593, fixed in GCC 13.
if(ACTIVESURF_NATIVE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(activesurf_warnings INTERFACE -Wno-maybe-uninitialized)
endif()

add_subdirectory(lib)
add_subdirectory(drivers)
include(cmake/install.cmake)

enable_testing()
add_subdirectory(tests)
