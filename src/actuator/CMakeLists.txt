file(GLOB actuator_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(spreadsim_actuator ${actuator_sources})
target_link_libraries(spreadsim_actuator PUBLIC spreadsim_core spreadsim_motion spreadsim_analysis
                      nlohmann_json::nlohmann_json)
