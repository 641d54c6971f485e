# `cmake --install build --prefix P`: the drivers, the libraries, their headers and a package
# configuration, so that a project of one's own does
#   find_package(activesurf REQUIRED)            # with P on CMAKE_PREFIX_PATH
#   target_link_libraries(my_program PRIVATE activesurf::activesurf)
# (examples/custom_term/). Headers go to P/include/activesurf/<layer>/..., and the include path
# is P/include/activesurf, so installed code includes them as the library does
# ("model/point_term.hpp").
include(CMakePackageConfigHelpers)

# One target for everything (the top layer pulls in the rest).
add_library(activesurf INTERFACE)
target_link_libraries(activesurf INTERFACE activesurf_app)

set(activesurf_layers mesh subdivision geometry model assembly integrators parallel events io simulation app studies)
set(activesurf_exported activesurf activesurf_cpu activesurf_blas)
foreach(layer IN LISTS activesurf_layers)
  set_target_properties(activesurf_${layer} PROPERTIES EXPORT_NAME ${layer})
  list(APPEND activesurf_exported activesurf_${layer})
endforeach()
set_target_properties(activesurf_cpu PROPERTIES EXPORT_NAME cpu)
set_target_properties(activesurf_blas PROPERTIES EXPORT_NAME blas)

# Installed programs find the serial OpenBLAS where the build did (the BLAS pin above relies
# on the executable's runpath): keep the link directories outside the build tree.
set_target_properties(activesurf-run activesurf-flow activesurf-geometry activesurf-workprecision
                      PROPERTIES INSTALL_RPATH_USE_LINK_PATH ON)
install(TARGETS activesurf-run activesurf-flow activesurf-geometry activesurf-workprecision
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${activesurf_exported} EXPORT activesurfTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/activesurf)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lib/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/activesurf
        FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/generated/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/activesurf)

set(activesurf_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/activesurf)
install(EXPORT activesurfTargets NAMESPACE activesurf:: DESTINATION ${activesurf_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/activesurfConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/activesurfConfig.cmake INSTALL_DESTINATION ${activesurf_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/activesurfConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/activesurfConfig.cmake ${PROJECT_BINARY_DIR}/activesurfConfigVersion.cmake
        DESTINATION ${activesurf_cmake_dir})

# activesurf-sweep: its launcher beside the drivers, and the Python package it runs.
install(PROGRAMS ${PROJECT_BINARY_DIR}/drivers/installed/activesurf-sweep DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/postproc/activesurf DESTINATION ${CMAKE_INSTALL_DATADIR}/activesurf/python
        FILES_MATCHING PATTERN "*.py")
