circumspect_add_test(fuzz_tests fuzz SOURCES generators_test.cpp mutator_test.cpp pslg_mutator_test.cpp
  DEPS circumspect::fuzz)
circumspect_add_test(campaign_tests fuzz SOURCES shrink_test.cpp sandbox_test.cpp campaign_test.cpp
  campaign_exec_test.cpp DEPS circumspect::campaign)
if(CIRCUMSPECT_TESTS)
  # External programs as subjects: registry/tests/exec_programs/ builds them.
  target_compile_definitions(campaign_tests PRIVATE
    CIRCUMSPECT_EXEC_PROGRAMS_DIR="${PROJECT_BINARY_DIR}/registry/tests/exec_programs")
  add_dependencies(campaign_tests exec_good exec_alloc)
endif()
