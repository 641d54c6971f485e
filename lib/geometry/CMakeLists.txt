add_library(activesurf_geometry
  surface_point.cpp
  surface_integrals.cpp
  limit_positions.cpp
  shape_speed.cpp
  sphere_fit.cpp
  contact_search.cpp
  self_contact_search.cpp
  limit_tessellation.cpp
  tessellation_queries.cpp
  star_refit.cpp
  dense_limit_surface.cpp
  net_relaxation.cpp
  surface_intersections.cpp
  remesh.cpp)
target_link_libraries(activesurf_geometry PUBLIC activesurf_subdivision PRIVATE nanoflann::nanoflann CGAL::CGAL $<BUILD_INTERFACE:activesurf_warnings>)
