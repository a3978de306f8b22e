file(GLOB study_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(spreadsim_study ${study_sources})
target_link_libraries(spreadsim_study PUBLIC spreadsim_process)
