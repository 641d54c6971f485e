add_library(activesurf_io
  config_reader.cpp
  text_parse.cpp
  output_file.cpp
  hdf5_file.cpp
  trajectory_file.cpp)
target_include_directories(activesurf_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/lib> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/activesurf>)
target_link_libraries(activesurf_io PUBLIC yaml-cpp HDF5::HDF5 activesurf_cpu PRIVATE $<BUILD_INTERFACE:activesurf_warnings>)
