# The `sinergia` Python module: core only (no Qt), numpy arrays in and out.
pybind11_add_module(sinergia_python MODULE
  sinergia_module.cpp py_convert.cpp py_scene.cpp py_synergy.cpp py_experiments.cpp)
target_link_libraries(sinergia_python PRIVATE sinergia::experiments sinergia::warnings)
set_target_properties(sinergia_python PROPERTIES
  OUTPUT_NAME sinergia
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

if(SINERGIA_BUILD_TESTS)
  add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -q ${CMAKE_SOURCE_DIR}/tests/python)
  set_tests_properties(python PROPERTIES ENVIRONMENT PYTHONPATH=${CMAKE_BINARY_DIR}/python)
endif()
