circumspect_add_test(predicates_tests predicates SOURCES kernel_test.cpp DEPS circumspect::predicates circumspect::oracle)
