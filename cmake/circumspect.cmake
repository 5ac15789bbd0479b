# Shared build settings for every part of circumspect.

# Warnings on for our own targets only (third-party headers are SYSTEM includes).
function(circumspect_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
endfunction()

# Floating-point code whose correctness proofs assume IEEE-754 binary64 with round-to-nearest and
# no contraction: an FMA formed by the compiler would change the rounding that error bounds count.
function(circumspect_strict_fp target)
  target_compile_options(${target} PRIVATE -ffp-contract=off -fno-fast-math)
endfunction()

if(CIRCUMSPECT_LIBFUZZER)
  # Coverage instrumentation for every library; the targets link libFuzzer's main themselves.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(CIRCUMSPECT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Installed headers keep their part paths under this root (cmake/install.cmake), so that
# #include "core/mesh.h" reads the same inside the tree and in a user's project.
include(GNUInstallDirs)
set(CIRCUMSPECT_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/circumspect)

# circumspect_add_library(NAME SOURCES... [DEPS ...])
#   One library per part, aliased as circumspect::NAME, the name it is also installed under
#   (EXPORT_NAME). The include root is the repository root, so a header is named by its part:
#   #include "core/mesh.h". Every library is recorded in CIRCUMSPECT_LIBRARIES for install.cmake.
function(circumspect_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(circumspect_${name} ${ARG_SOURCES})
  add_library(circumspect::${name} ALIAS circumspect_${name})
  set_target_properties(circumspect_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(circumspect_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CIRCUMSPECT_INSTALL_INCLUDEDIR}>)
  # Our headers use C++20; a user's project that links us gets at least that.
  target_compile_features(circumspect_${name} PUBLIC cxx_std_20)
  target_link_libraries(circumspect_${name} PUBLIC ${ARG_DEPS})
  circumspect_warnings(circumspect_${name})
  set_property(GLOBAL APPEND PROPERTY CIRCUMSPECT_LIBRARIES ${name})
endfunction()

# circumspect_add_test(NAME LABEL SOURCES... [DEPS ...])
#   A Catch2 executable, registered test by test in CTest and labelled by part (ctest -L LABEL).
#   Test data is found through CIRCUMSPECT_SOURCE_DIR, never through the working directory.
function(circumspect_add_test name label)
  if(NOT CIRCUMSPECT_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  if(NOT TARGET circumspect_catch_main)
    # Compiled once: Catch2's main is the slowest translation unit of the suite.
    add_library(circumspect_catch_main STATIC ${PROJECT_SOURCE_DIR}/cmake/catch_main.cpp)
    target_link_libraries(circumspect_catch_main PUBLIC Catch2::Catch2)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE circumspect_catch_main ${ARG_DEPS})
  target_compile_definitions(${name} PRIVATE
    CIRCUMSPECT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  circumspect_warnings(${name})
  catch_discover_tests(${name} PROPERTIES LABELS ${label})
endfunction()
