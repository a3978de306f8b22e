file(GLOB study_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(spreadsim_study ${study_sources})
target_link_libraries(spreadsim_study PUBLIC spreadsim_process)
# Open MPI (Debian's libopenmpi-dev) lets `spreadsim study` spread cases over the ranks of an
# MPI run; without it the study runs on one machine.
if(SPREADSIM_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only, not the deprecated C++ bindings
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  target_compile_definitions(spreadsim_study PRIVATE SPREADSIM_HAVE_MPI)
  target_link_libraries(spreadsim_study PRIVATE MPI::MPI_CXX)
  set(SPREADSIM_MPIEXEC "${MPIEXEC_EXECUTABLE}" PARENT_SCOPE)  # for the tests
endif()
