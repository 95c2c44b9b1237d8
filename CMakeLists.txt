cmake_minimum_required(VERSION 3.22)
project(Sinergia VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SINERGIA_BUILD_TESTS "Build the test suite" ON)
option(SINERGIA_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(SINERGIA_WERROR "Treat warnings as errors" OFF)
set(SINERGIA_SANITIZE "" CACHE STRING "Sanitizer build: address or thread (empty: none)")
set_property(CACHE SINERGIA_SANITIZE PROPERTY STRINGS "" address thread)

include(cmake/SinergiaWarnings.cmake)
include(cmake/SinergiaSanitize.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(core)
add_subdirectory(app)

if(SINERGIA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SINERGIA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
