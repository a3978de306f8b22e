file(GLOB io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(spreadsim_io ${io_sources})
target_link_libraries(spreadsim_io PUBLIC spreadsim_dem spreadsim_analysis nlohmann_json::nlohmann_json PNG::PNG ZLIB::ZLIB)
