# `import spreadsim`: the C++ libraries bound with pybind11, built into python/ of the build tree
# and installed into <prefix>/lib/python3.X/site-packages (the user site under ~/.local).
pybind11_add_module(spreadsim_python module.cpp scenario_bindings.cpp result_bindings.cpp
                    analysis_bindings.cpp powder_bindings.cpp kinematics_bindings.cpp
                    xray_bindings.cpp actuator_bindings.cpp conversions.cpp)
set_target_properties(spreadsim_python PROPERTIES OUTPUT_NAME spreadsim
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(spreadsim_python PRIVATE spreadsim_study spreadsim_process spreadsim_actuator)
set(SPREADSIM_PYTHON_SITE lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages)
install(TARGETS spreadsim_python LIBRARY DESTINATION ${SPREADSIM_PYTHON_SITE})

if(SPREADSIM_TESTS)
  # The bindings against the CLI on the same inputs (python3-pytest); one run, not per thread
  # count.
  add_test(NAME PythonModule
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(PythonModule PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SPREADSIM_BINARY=$<TARGET_FILE:spreadsim>;SPREADSIM_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endif()
