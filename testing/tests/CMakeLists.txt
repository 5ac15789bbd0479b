circumspect_add_test(testing_tests testing SOURCES catch2_test.cpp DEPS circumspect::catch2)
