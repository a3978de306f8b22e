add_executable(spreadsim main.cpp run_command.cpp analyze_command.cpp bench_command.cpp)
target_link_libraries(spreadsim PRIVATE spreadsim_process CLI11::CLI11)
set_target_properties(spreadsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
