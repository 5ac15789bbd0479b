circumspect_add_library(fuzz SOURCES decode.cpp generators.cpp
  DEPS circumspect::core circumspect::predicates circumspect::oracle)

# circumspect_fuzz_target(NAME SOURCE)
#   With CIRCUMSPECT_LIBFUZZER: a libFuzzer binary NAME. Otherwise: replay_NAME, the same target
#   linked with the replay driver, and a CTest test that replays corpus/NAME/.
function(circumspect_fuzz_target name source)
  if(CIRCUMSPECT_LIBFUZZER)
    add_executable(${name} ${source})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE circumspect::fuzz)
    circumspect_warnings(${name})
  else()
    add_executable(replay_${name} ${source} replay_main.cpp)
    target_link_libraries(replay_${name} PRIVATE circumspect::fuzz)
    circumspect_warnings(replay_${name})
    if(CIRCUMSPECT_TESTS)
      add_test(NAME replay.${name}
               COMMAND replay_${name} ${PROJECT_SOURCE_DIR}/corpus/${name})
      set_tests_properties(replay.${name} PROPERTIES LABELS fuzz)
    endif()
  endif()
endfunction()

add_subdirectory(tests)

circumspect_fuzz_target(fuzz_predicates targets/fuzz_predicates.cpp)
circumspect_fuzz_target(fuzz_io targets/fuzz_io.cpp)

# `fuzz_targets` builds every target in either mode.
add_custom_target(fuzz_targets)
if(CIRCUMSPECT_LIBFUZZER)
  add_dependencies(fuzz_targets fuzz_predicates fuzz_io)
else()
  add_dependencies(fuzz_targets replay_fuzz_predicates replay_fuzz_io)
endif()
