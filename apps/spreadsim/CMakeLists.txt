file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(spreadsim ${command_sources})
target_link_libraries(spreadsim PRIVATE spreadsim_study spreadsim_process spreadsim_actuator CLI11::CLI11)
set_target_properties(spreadsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
