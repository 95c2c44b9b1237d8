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
  set(_python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SINERGIA_CLI=$<TARGET_FILE:sinergia-cli>")
  # an instrumented module needs its sanitizer's runtime loaded first into the (plain) interpreter;
  # the interpreter's own allocations are not this project's, so leaks are not reported there
  if(SINERGIA_SANITIZE STREQUAL "address")
    # libstdc++ too: ASan looks up the real __cxa_throw when it starts, and the interpreter has not
    # loaded libstdc++ then ("CHECK failed ... real___cxa_throw" at the module's first exception)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE _runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE _cxx OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND _python_env "LD_PRELOAD=${_runtime}:${_cxx}" "ASAN_OPTIONS=detect_leaks=0")
  elseif(SINERGIA_SANITIZE STREQUAL "thread")
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libtsan.so OUTPUT_VARIABLE _runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND _python_env "LD_PRELOAD=${_runtime}")
  endif()
  set_tests_properties(python PROPERTIES ENVIRONMENT "${_python_env}")
endif()
