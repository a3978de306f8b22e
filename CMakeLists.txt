cmake_minimum_required(VERSION 3.22)
project(spreadsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SPREADSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPREADSIM_NATIVE "Optimise for the building machine (-march=native)" ON)
option(SPREADSIM_TESTS "Build the test suite" ON)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)  # GCC 12 false positives inside std::string
endif()
if(SPREADSIM_NATIVE AND NOT SPREADSIM_SANITIZE)
  add_compile_options(-march=native)
endif()
if(SPREADSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the shared reference data and benchmark workloads live (beside the checkout).
set(SPREADSIM_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Folder with reference/ and bench/")
configure_file(src/core/build_info.hpp.in ${CMAKE_BINARY_DIR}/generated/spreadsim/build_info.hpp @ONLY)

add_subdirectory(src/core)
add_subdirectory(src/dem)
add_subdirectory(src/io)
add_subdirectory(src/process)
add_subdirectory(apps/spreadsim)

if(SPREADSIM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
