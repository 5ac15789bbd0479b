circumspect_add_test(predicates_tests predicates
  SOURCES kernel_test.cpp exact_test.cpp laws_test.cpp naive_test.cpp construct_test.cpp
  DEPS circumspect::predicates circumspect::oracle circumspect::fuzz)
