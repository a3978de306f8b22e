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
option(SPREADSIM_BENCHMARKS "Build the micro-benchmarks (Google Benchmark)" ON)
option(SPREADSIM_MPI "Use MPI, when found, to run studies across machines" ON)
option(SPREADSIM_PYTHON "Build the Python module (pybind11), when found" ON)
option(SPREADSIM_FUZZ "Build the libFuzzer targets of the file readers (clang only; scripts/fuzz.sh)" OFF)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(TIFF REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

add_compile_options(-Wall -Wextra -Wpedantic)
# The contact law's batch loop (dem/pair_batch.hpp) vectorises only with these two. Nothing
# reads errno after a math call, or without the first every sqrt keeps a branch to set it. Nothing
# enables floating-point traps, and without the second the compiler may not compute a division or
# square root that only one side of a select needs; AVX-512 masks that, AVX2 and SSE2 cannot.
# Neither changes a computed value.
add_compile_options(-fno-math-errno -fno-trapping-math)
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
if(SPREADSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SPREADSIM_FUZZ needs clang++ (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Every library is instrumented for coverage and the sanitizers; only the fuzz targets link
  # libFuzzer's main (fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# `import spreadsim` (python/): pybind11 and Debian's interpreter, where python3-numpy installs. The
# module links the libraries into a shared object, so they are compiled position-independent;
# without semantic interposition calls inside them stay direct, as in the executable. Not under
# the sanitizers: an instrumented module does not load into an uninstrumented interpreter.
if(SPREADSIM_PYTHON AND NOT SPREADSIM_SANITIZE AND NOT SPREADSIM_FUZZ)
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      add_compile_options(-fno-semantic-interposition)
    endif()
  else()
    message(STATUS "pybind11 not found (Debian's pybind11-dev): no Python module")
  endif()
endif()

# Where the shared reference data and benchmark workloads live (beside the checkout).
set(SPREADSIM_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Folder with bench/ (the shared workloads) and reference/")
# The reference study's tables, shipped with the sources (data/reference/README.md).
set(SPREADSIM_REFERENCE_DIR "${CMAKE_SOURCE_DIR}/data/reference" CACHE PATH "Folder with the reference tables")
include(GNUInstallDirs)
# What an installed spreadsim reads beside its binary (src/core/data_dir.hpp).
install(DIRECTORY scenarios tools DESTINATION ${CMAKE_INSTALL_DATADIR}/spreadsim)
install(DIRECTORY data/reference DESTINATION ${CMAKE_INSTALL_DATADIR}/spreadsim/data)
install(DIRECTORY bench/workloads DESTINATION ${CMAKE_INSTALL_DATADIR}/spreadsim/bench)
configure_file(src/core/build_info.hpp.in ${CMAKE_BINARY_DIR}/generated/spreadsim/build_info.hpp @ONLY)

add_subdirectory(src/core)
add_subdirectory(src/powder)
add_subdirectory(src/motion)
add_subdirectory(src/analysis)
add_subdirectory(src/xray)
add_subdirectory(src/actuator)
add_subdirectory(src/geometry)
add_subdirectory(src/dem)
add_subdirectory(src/io)
add_subdirectory(src/process)
add_subdirectory(src/study)
add_subdirectory(src/keys)
add_subdirectory(src/report)
add_subdirectory(apps/spreadsim)

if(SPREADSIM_BENCHMARKS AND NOT SPREADSIM_SANITIZE)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench/micro)
endif()

if(SPREADSIM_FUZZ)
  add_subdirectory(fuzz)
endif()

if(SPREADSIM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(pybind11_FOUND)
  add_subdirectory(python)
endif()
