circumspect_add_test(oracle_tests oracle SOURCES exact_test.cpp brute_force_test.cpp exact_extra_test.cpp DEPS circumspect::oracle)
circumspect_add_test(peers_tests peers SOURCES peers_test.cpp
  DEPS circumspect::peers circumspect::properties circumspect::fuzz)
