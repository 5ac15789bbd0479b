circumspect_add_test(fuzz_tests fuzz SOURCES generators_test.cpp mutator_test.cpp pslg_mutator_test.cpp
  DEPS circumspect::fuzz)
circumspect_add_test(campaign_tests fuzz SOURCES shrink_test.cpp sandbox_test.cpp campaign_test.cpp
  DEPS circumspect::campaign)
