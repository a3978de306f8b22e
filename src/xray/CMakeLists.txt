file(GLOB xray_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(spreadsim_xray ${xray_sources})
target_link_libraries(spreadsim_xray PUBLIC spreadsim_analysis TIFF::TIFF)
