# libFuzzer targets for every reader of user files, built with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer (SPREADSIM_FUZZ; scripts/fuzz.sh builds and runs them).
set(fuzz_targets scenario particle_table vtp_frame stl tiff actuator_trace checkpoint)
set(fuzz_libraries spreadsim_process spreadsim_xray spreadsim_actuator)
foreach(name ${fuzz_targets})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${fuzz_libraries})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND fuzz_binaries fuzz_${name})
endforeach()
add_executable(fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE ${fuzz_libraries})
add_custom_target(fuzzers DEPENDS ${fuzz_binaries} fuzz_seeds)
