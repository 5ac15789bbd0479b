circumspect_add_test(core_tests core SOURCES io_test.cpp DEPS circumspect::core)
