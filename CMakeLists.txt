cmake_minimum_required(VERSION 3.25)
project(circumspect VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(CIRCUMSPECT_TESTS "Build the Catch2 test suite" ON)
option(CIRCUMSPECT_BENCH "Build the benchmarks in bench/" ON)
option(CIRCUMSPECT_LIBFUZZER "Build fuzz targets as libFuzzer binaries (needs clang)" OFF)
option(CIRCUMSPECT_SANITIZE "Build everything with ASan + UBSan" OFF)

include(cmake/circumspect.cmake)

if(CIRCUMSPECT_TESTS)
  enable_testing()
  find_package(Catch2 2.13 REQUIRED)
  include(Catch)
endif()

# Parts, in dependency order (DESIGN.md: arrows point down).
add_subdirectory(core)
add_subdirectory(predicates)
add_subdirectory(oracle)
add_subdirectory(impl)
add_subdirectory(properties)
add_subdirectory(registry)
add_subdirectory(fuzz)
add_subdirectory(bench)  # circumspect::bench always (the CLI's `bench`); the programs if CIRCUMSPECT_BENCH
add_subdirectory(cli)
add_subdirectory(testing)

# The installed CMake package (find_package(circumspect)), and the examples/ project that CI
# builds against it: scripts/examples.sh installs this build into a temporary prefix.
include(cmake/install.cmake)
if(CIRCUMSPECT_TESTS)
  add_test(NAME examples.installed_package
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/examples.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(examples.installed_package PROPERTIES LABELS examples TIMEOUT 600)
endif()
