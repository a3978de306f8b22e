file(GLOB analysis_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(spreadsim_analysis ${analysis_sources})
target_link_libraries(spreadsim_analysis PUBLIC spreadsim_core PkgConfig::FFTW3)
