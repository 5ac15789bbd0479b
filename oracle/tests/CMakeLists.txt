circumspect_add_test(oracle_tests oracle SOURCES exact_test.cpp DEPS circumspect::oracle)
