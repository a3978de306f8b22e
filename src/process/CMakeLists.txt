file(GLOB process_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(spreadsim_process ${process_sources})
target_link_libraries(spreadsim_process PUBLIC spreadsim_actuator spreadsim_io spreadsim_xray spreadsim_powder spreadsim_analysis)
