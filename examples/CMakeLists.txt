# A user's project that tests its own triangulator with circumspect, built against the
# installed package: cmake -S examples -B B -DCMAKE_PREFIX_PATH=PREFIX (scripts/examples.sh).
# It is not part of the main build; it sees circumspect only through find_package.
cmake_minimum_required(VERSION 3.25)
project(circumspect_examples LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# catch2: the matchers; registry: circumspect's own triangulators, as a reference to compare with.
find_package(circumspect 0.1 REQUIRED COMPONENTS catch2 registry)
find_package(GTest REQUIRED)
enable_testing()

# The "user's" triangulator under test.
add_library(grid_triangulation STATIC grid_triangulation.cpp)
target_link_libraries(grid_triangulation PUBLIC circumspect::core)

set(example_data "${CMAKE_CURRENT_SOURCE_DIR}/data")

# Catch2, with the matchers: REQUIRE_THAT(mesh, circumspect::IsDelaunayOf(input)).
add_executable(catch2_example catch2_example.cpp)
target_link_libraries(catch2_example PRIVATE grid_triangulation circumspect::catch2)
target_compile_definitions(catch2_example PRIVATE EXAMPLE_DATA="${example_data}")
add_test(NAME catch2_example COMMAND catch2_example)

# GoogleTest, calling the checkers directly and comparing with a reference triangulator.
add_executable(gtest_example gtest_example.cpp)
target_link_libraries(gtest_example PRIVATE grid_triangulation circumspect::properties
  circumspect::registry GTest::gtest_main)
target_compile_definitions(gtest_example PRIVATE EXAMPLE_DATA="${example_data}")
add_test(NAME gtest_example COMMAND gtest_example)
