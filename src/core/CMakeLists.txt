add_library(spreadsim_core error.cpp config.cpp progress.cpp csv_table.cpp idle_cores.cpp)
target_include_directories(spreadsim_core PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(spreadsim_core PUBLIC tomlplusplus::tomlplusplus)
