file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(spreadsim_report ${report_sources})
target_link_libraries(spreadsim_report PUBLIC spreadsim_study)
