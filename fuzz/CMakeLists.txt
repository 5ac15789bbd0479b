# Two libraries, so that a triangulator's unit tests can use the generators without linking every
# implementation:
#   circumspect::fuzz      generators, structural decoding, the point mutator (core, predicates,
#                          oracle only)
#   circumspect::campaign  the shrinker, the sandbox that runs a case in a child process, and the
#                          `run` campaign (adds the registry and the checkers)
circumspect_add_library(fuzz SOURCES decode.cpp generators.cpp pslg_families.cpp mutator.cpp pslg_mutator.cpp
  DEPS circumspect::core circumspect::predicates circumspect::oracle)
find_package(nlohmann_json REQUIRED)
circumspect_add_library(campaign SOURCES shrink.cpp sandbox.cpp campaign.cpp report.cpp
  DEPS circumspect::fuzz circumspect::registry circumspect::properties)
# nlohmann-json carries verdicts from a case's child process and writes the JSON report.
target_link_libraries(circumspect_campaign PRIVATE nlohmann_json::nlohmann_json)

# circumspect_fuzz_target(NAME SOURCE... [DEPS ...] [MUTATOR | PSLG_MUTATOR])
#   With CIRCUMSPECT_LIBFUZZER: a libFuzzer binary NAME (MUTATOR adds the structure-aware point
#   mutator, PSLG_MUTATOR the PSLG one, as LLVMFuzzerCustomMutator). Otherwise: replay_NAME, the same target linked with the
#   replay driver, and a CTest test that replays corpus/NAME/.
set(CIRCUMSPECT_FUZZ_TARGETS "" CACHE INTERNAL "")
# How a libFuzzer target links its engine; OSS-Fuzz and ClusterFuzzLite pass $LIB_FUZZING_ENGINE
# (fuzz/build.sh), which may name another engine or a driver library.
set(CIRCUMSPECT_FUZZ_ENGINE "-fsanitize=fuzzer" CACHE STRING "link flags of the fuzzing engine")
separate_arguments(circumspect_fuzz_engine UNIX_COMMAND "${CIRCUMSPECT_FUZZ_ENGINE}")
function(circumspect_fuzz_target name)
  cmake_parse_arguments(ARG "MUTATOR;PSLG_MUTATOR" "" "SOURCES;DEPS;DEFINES" ${ARGN})
  if(CIRCUMSPECT_LIBFUZZER)
    set(exe ${name})
    set(sources ${ARG_SOURCES})
    if(ARG_MUTATOR)
      list(APPEND sources targets/point_mutator.cpp)
    elseif(ARG_PSLG_MUTATOR)
      list(APPEND sources targets/pslg_mutator.cpp)
    endif()
    add_executable(${exe} ${sources})
    target_link_options(${exe} PRIVATE ${circumspect_fuzz_engine})
  else()
    set(exe replay_${name})
    add_executable(${exe} ${ARG_SOURCES} replay_main.cpp)
    if(CIRCUMSPECT_TESTS)
      add_test(NAME replay.${name}
               COMMAND ${exe} ${PROJECT_SOURCE_DIR}/corpus/${name})
      set_tests_properties(replay.${name} PROPERTIES LABELS fuzz)
    endif()
  endif()
  target_link_libraries(${exe} PRIVATE circumspect::fuzz ${ARG_DEPS})
  target_compile_definitions(${exe} PRIVATE ${ARG_DEFINES})
  circumspect_warnings(${exe})
  set(CIRCUMSPECT_FUZZ_TARGETS ${CIRCUMSPECT_FUZZ_TARGETS} ${exe} CACHE INTERNAL "")
endfunction()

add_subdirectory(tests)

circumspect_fuzz_target(fuzz_predicates SOURCES targets/fuzz_predicates.cpp)
circumspect_fuzz_target(fuzz_io SOURCES targets/fuzz_io.cpp)
# One target per reference triangulator: the same source, the implementation named at build time.
foreach(impl bowyer-watson dnc flip sweep lift)
  string(REPLACE "-" "_" id ${impl})
  circumspect_fuzz_target(fuzz_${id} SOURCES targets/fuzz_impl.cpp MUTATOR
    DEPS circumspect::registry circumspect::properties
    DEFINES CIRCUMSPECT_FUZZ_IMPL="${impl}")
endforeach()
circumspect_fuzz_target(fuzz_differential SOURCES targets/fuzz_differential.cpp MUTATOR
  DEPS circumspect::registry circumspect::properties)

# The constrained targets: `cdt` once impl/cdt is registered, its CGAL peer (the same claims and
# conventions) until then; fuzz_cdt_differential compares the one with cgal-cdt.
if(TARGET circumspect::impl_cdt)
  set(circumspect_fuzz_cdt_impl cdt)
else()
  set(circumspect_fuzz_cdt_impl cgal-cdt)
endif()
message(STATUS "fuzz_cdt and fuzz_cdt_differential fuzz '${circumspect_fuzz_cdt_impl}'")
foreach(target fuzz_cdt fuzz_cdt_differential)
  circumspect_fuzz_target(${target} SOURCES targets/${target}.cpp PSLG_MUTATOR
    DEPS circumspect::registry circumspect::properties
    DEFINES CIRCUMSPECT_FUZZ_IMPL="${circumspect_fuzz_cdt_impl}")
endforeach()

# fuzz_refine: `refine` called directly (impl/cdt/refine.h), for its RefineStats: whether it
# stopped at its Steiner budget decides which bounds the quality check holds it to. Its own
# custom mutator (bounds byte + the PSLG mutator) exists only with libFuzzer.
if(TARGET circumspect::impl_cdt)
  set(circumspect_refine_defines "")
  if(CIRCUMSPECT_LIBFUZZER)
    set(circumspect_refine_defines CIRCUMSPECT_FUZZ_REFINE_MUTATOR)
  endif()
  circumspect_fuzz_target(fuzz_refine SOURCES targets/fuzz_refine.cpp
    DEPS circumspect::impl_cdt circumspect::properties
    DEFINES ${circumspect_refine_defines})
endif()

# `fuzz_targets` builds every target in either mode.
add_custom_target(fuzz_targets)
add_dependencies(fuzz_targets ${CIRCUMSPECT_FUZZ_TARGETS})
