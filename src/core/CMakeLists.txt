add_library(spreadsim_core error.cpp config.cpp key_log.cpp progress.cpp csv_table.cpp data_dir.cpp idle_cores.cpp source_commit.cpp standard_normal.cpp stop_signals.cpp)
target_include_directories(spreadsim_core PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(spreadsim_core PUBLIC tomlplusplus::tomlplusplus ${CMAKE_DL_LIBS})  # dladdr: data_dir.cpp
add_custom_target(spreadsim_source_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/spreadsim/source_commit.hpp
          -P ${CMAKE_SOURCE_DIR}/cmake/source_commit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/spreadsim/source_commit.hpp
  VERBATIM)
add_dependencies(spreadsim_core spreadsim_source_commit)
