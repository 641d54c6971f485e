add_library(activesurf_mesh
  triangle_mesh.cpp
  mesh_validation.cpp
  icosphere.cpp
  loop_subdivision.cpp
  mesh_quality.cpp)
target_include_directories(activesurf_mesh PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(activesurf_mesh PUBLIC Eigen3::Eigen PRIVATE activesurf_warnings)
