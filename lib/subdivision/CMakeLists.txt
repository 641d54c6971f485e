add_library(activesurf_subdivision
  quadrature.cpp
  box_spline.cpp
  loop_patch.cpp
  basis_table.cpp)
target_link_libraries(activesurf_subdivision PUBLIC activesurf_mesh PRIVATE $<BUILD_INTERFACE:activesurf_warnings>)
