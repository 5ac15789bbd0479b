circumspect_add_test(impl_cdt_tests impl SOURCES cdt_test.cpp DEPS circumspect::impl_cdt circumspect::fuzz)
