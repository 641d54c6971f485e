add_library(activesurf_io
  config_reader.cpp
  text_parse.cpp
  output_file.cpp
  hdf5_file.cpp
  trajectory_file.cpp)
target_include_directories(activesurf_io PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(activesurf_io PUBLIC yaml-cpp HDF5::HDF5 PRIVATE activesurf_warnings)
