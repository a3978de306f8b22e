add_library(spreadsim_io particle_table.cpp run_folder.cpp vtk_writer.cpp)
target_link_libraries(spreadsim_io PUBLIC spreadsim_dem nlohmann_json::nlohmann_json)
