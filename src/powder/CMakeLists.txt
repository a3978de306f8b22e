file(GLOB powder_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(spreadsim_powder ${powder_sources})
target_link_libraries(spreadsim_powder PUBLIC spreadsim_core)
