file(GLOB keys_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(spreadsim_keys ${keys_sources})
target_link_libraries(spreadsim_keys PUBLIC spreadsim_study spreadsim_actuator)
