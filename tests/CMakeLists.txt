find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(spreadsim_tests ${test_sources})
target_link_libraries(spreadsim_tests PRIVATE spreadsim_keys spreadsim_study spreadsim_process spreadsim_actuator spreadsim_report GTest::gtest_main)
target_compile_definitions(spreadsim_tests PRIVATE
  SPREADSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SPREADSIM_BINARY="$<TARGET_FILE:spreadsim>")
add_dependencies(spreadsim_tests spreadsim)
if(SPREADSIM_MPIEXEC)
  target_compile_definitions(spreadsim_tests PRIVATE SPREADSIM_MPIEXEC="${SPREADSIM_MPIEXEC}")
endif()

# Every test runs at one and at two threads (DESIGN: same results for any thread count).
foreach(threads 1 2)
  gtest_discover_tests(spreadsim_tests
    TEST_PREFIX "threads${threads}."
    PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=${threads}"
    DISCOVERY_TIMEOUT 60)
endforeach()

# The batched contact law must stay vectorised (see check_vectorised.sh); x86-64 release builds.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT SPREADSIM_SANITIZE AND CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME ContactLawIsVectorised COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_vectorised.sh $<TARGET_FILE:spreadsim>)
endif()

# `cmake --install` gives a spreadsim that runs from any folder (src/core/data_dir.hpp).
add_test(NAME InstalledBinaryRunsFromAnyFolder COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installed_binary.sh ${CMAKE_BINARY_DIR})

# The kernels shared by every backend compile for the device (tests/device/).
add_subdirectory(device)
