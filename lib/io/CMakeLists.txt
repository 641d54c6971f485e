add_library(activesurf_io
  config_reader.cpp)
target_include_directories(activesurf_io PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(activesurf_io PUBLIC yaml-cpp PRIVATE activesurf_warnings)
