file(GLOB motion_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(spreadsim_motion ${motion_sources})
target_link_libraries(spreadsim_motion PUBLIC spreadsim_core)
