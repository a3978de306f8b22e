file(GLOB geometry_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(spreadsim_geometry ${geometry_sources})
target_link_libraries(spreadsim_geometry PUBLIC spreadsim_core)
