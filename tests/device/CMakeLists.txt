# The ctest DeviceCleanKernels compiles src/dem/kernels/ with nvcc for the GPUs a device backend
# targets (A100: sm_80, H100/H200: sm_90). The CUDA toolkit is found on PATH or in
# /usr/local/cuda; without it the test is skipped with a message.
include(CheckLanguage)
if(NOT DEFINED CMAKE_CUDA_COMPILER AND NOT DEFINED ENV{CUDACXX} AND EXISTS /usr/local/cuda/bin/nvcc)
  set(CMAKE_CUDA_COMPILER /usr/local/cuda/bin/nvcc)
endif()
check_language(CUDA)
if(CMAKE_CUDA_COMPILER)
  set(CMAKE_CUDA_ARCHITECTURES 80 90)
  enable_language(CUDA)
  # The host build's flags are gcc's (-Wpedantic rejects nvcc's own line markers). CMake 3.25
  # knows no C++20 flag for nvcc, which has had one since CUDA 12.
  set_property(DIRECTORY PROPERTY COMPILE_OPTIONS "")
  if(NOT DEFINED CMAKE_CUDA20_STANDARD_COMPILE_OPTION)
    set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION "-std=c++20")
    set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION "-std=c++20")
  endif()
  add_library(spreadsim_device_clean_kernels OBJECT EXCLUDE_FROM_ALL kernels_device_clean.cu)
  set_target_properties(spreadsim_device_clean_kernels PROPERTIES CUDA_ARCHITECTURES "80;90" CUDA_STANDARD 20
                                                                  CUDA_STANDARD_REQUIRED ON)
  target_include_directories(spreadsim_device_clean_kernels PRIVATE ${CMAKE_SOURCE_DIR}/src)
  # std::max and std::numbers::pi are constexpr host code; every other warning is an error.
  target_compile_options(spreadsim_device_clean_kernels PRIVATE --expt-relaxed-constexpr -Werror all-warnings)
  add_test(NAME DeviceCleanKernels
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target spreadsim_device_clean_kernels)
else()
  message(STATUS "nvcc not found: the ctest DeviceCleanKernels is skipped (install the CUDA toolkit to run it)")
  add_test(NAME DeviceCleanKernels COMMAND ${CMAKE_COMMAND} -E echo "skipped: no nvcc to compile src/dem/kernels/ for the device")
  set_tests_properties(DeviceCleanKernels PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: no nvcc")
endif()
