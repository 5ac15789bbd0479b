circumspect_add_test(fuzz_tests fuzz SOURCES generators_test.cpp mutator_test.cpp
  DEPS circumspect::fuzz)
