add_library(activesurf_mesh
  triangle_mesh.cpp
  mesh_validation.cpp
  icosphere.cpp
  loop_subdivision.cpp
  mesh_quality.cpp)
target_include_directories(activesurf_mesh PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/lib> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/activesurf>)
target_link_libraries(activesurf_mesh PUBLIC Eigen3::Eigen activesurf_cpu PRIVATE $<BUILD_INTERFACE:activesurf_warnings>)
