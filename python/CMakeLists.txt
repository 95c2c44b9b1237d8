# The `sinergia` Python module: core only (no Qt), numpy arrays in and out.
# NO_EXTRAS: no link-time optimisation (the hot loops are in core) and no stripping
pybind11_add_module(sinergia_python MODULE NO_EXTRAS
  sinergia_module.cpp py_convert.cpp py_scene.cpp py_synergy.cpp py_experiments.cpp)
target_link_libraries(sinergia_python PRIVATE sinergia::experiments sinergia::warnings)
set_target_properties(sinergia_python PROPERTIES
  OUTPUT_NAME sinergia
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

if(SINERGIA_BUILD_TESTS)
  add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python)
  # the CLI cross-checks collisions when it is built
  set_tests_properties(python PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SINERGIA_CLI=$<TARGET_FILE:sinergia-cli>")
endif()
